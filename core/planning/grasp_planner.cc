#include "core/planning/grasp_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "absl/strings/str_cat.h"

#include "core/common/status_macros.h"
#include "core/fitting/bore_centre.h"
#include "core/fitting/shaft_axis.h"
#include "core/fitting/squeeze_angle.h"
#include "core/planning/finger_seating.h"

namespace fitgrasp {
namespace {

using Clock = std::chrono::steady_clock;

double Ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

// The outcome of one seed: an accepted grasp or a rejection reason, and its regret.
struct SeedEvaluation {
  bool accepted = false;
  std::string reason;
  std::string detail;  // ISF's reason text (SeedOutcome::detail).
  double regret = 1.0;
  GraspCandidate grasp;
};

// Regret of a seed for the guided sampling: fitting error, collision and reachability
// (paper Sec. III-B.2), each in [0, 1]; ISF losing the surface is the worst outcome.
// Regret reported for a seed skipped because it starts on an accepted grasp.
constexpr double kDuplicateRegret = 0.75;
// Proposals (ISF runs plus skipped seeds) per ISF run of the budget before the explorer counts
// as exhausted.
constexpr int kMaxProposalsPerRun = 4;

double Regret(double fit_term, bool collision, bool unreachable) {
  return std::clamp(
      0.5 * fit_term + 0.3 * (collision ? 1.0 : 0.0) + 0.2 * (unreachable ? 1.0 : 0.0), 0.0, 1.0);
}

// Height of the finger bodies' lowest vertex above the support plane (measured toward the sensor).
double LowestFingertipHeight(const GripperModel& gripper, const PlanningScene& scene,
                             const Eigen::Isometry3d& X_CG, double width) {
  const PlaneFit& floor = *scene.support_plane();  // Oriented toward the sensor.
  double lowest = std::numeric_limits<double>::infinity();
  for (int f = 0; f < 2; ++f) {
    const Eigen::Isometry3d X = X_CG * gripper.FingerOffset(f, width);
    const TriangleMesh& body = gripper.spec().fingers[static_cast<size_t>(f)].body;
    for (int v = 0; v < body.num_vertices(); ++v) {
      const Eigen::Vector3d p = X * Eigen::Vector3d(body.vertices.col(v));
      lowest = std::min(lowest, floor.normal.dot(p) + floor.offset);
    }
  }
  return lowest;
}

// How far `fit` may move down its approach (+z_G, metres) before its fingertips come closer to
// the floor than the planner keeps them (negative: they already are); nullopt when the approach
// drops less than 0.2 m a metre toward the floor. Needs scene.support_plane().
std::optional<double> TravelToFloorClearance(const GripperModel& gripper,
                                             const PlanningScene& scene, const IsfResult& fit,
                                             const PlannerOptions& o) {
  const double clearance =
      std::max(o.floor_clearance, o.floor_clearance_sigmas * scene.floor_noise());
  const Eigen::Vector3d& up = scene.support_plane()->normal;  // Toward the sensor.
  const double rise = -fit.X_CG.linear().col(2).dot(up);      // Height per metre along −z_G.
  if (rise < 0.2) return std::nullopt;
  return (LowestFingertipHeight(gripper, scene, fit.X_CG, fit.width) - clearance) / rise;
}

// Backs a fit off along its approach until the fingertips clear the floor, and re-scores it.
absl::StatusOr<IsfResult> LiftClearOfFloor(const GripperModel& gripper, const PlanningScene& scene,
                                           const IsfResult& fit, const PlannerOptions& o) {
  const std::optional<double> travel = TravelToFloorClearance(gripper, scene, fit, o);
  if (!travel || *travel >= 0.0 || -*travel > o.max_floor_lift) return fit;
  Eigen::Isometry3d lifted = fit.X_CG;
  lifted.translation() += *travel * fit.X_CG.linear().col(2);
  IsfResult scored = RescoreMovedFit(gripper, scene.pyramid(), fit, lifted, fit.width, o.isf);
  return scored.ok() ? scored : fit;
}

// Fraction of `pairs` (level 0) whose scene point is virtual (side completion's walls), 0..1.
double VirtualSupport(const PlanningScene& scene, const Correspondences& pairs) {
  if (pairs.size() == 0) return 0.0;
  int virtual_pairs = 0;
  for (const int i : pairs.scene_index) virtual_pairs += scene.IsVirtualSurfacePoint(i) ? 1 : 0;
  return static_cast<double>(virtual_pairs) / pairs.size();
}

// Checks one fitted grasp: width, coverage, residual, region, reach, collision.
SeedEvaluation Check(const GripperModel& gripper, const GripperCollisionVolume& collision,
                     const PlanningScene& scene, const PlannerOptions& o, const Seed& seed,
                     absl::StatusOr<IsfResult> fit) {
  SeedEvaluation e;
  if (fit.ok() && fit->ok() && o.max_floor_lift > 0.0 && scene.support_plane()) {
    fit = LiftClearOfFloor(gripper, scene, *fit, o);
  }
  if (fit.ok() && fit->ok() && o.align_pads) {
    fit = AlignPadsToFaces(gripper, scene.pyramid(), *fit, o.isf, o.pad_alignment);
  }
  if (fit.ok() && fit->ok() && o.seat_on_round_section) {
    // Lowered no closer to the floor than LiftClearOfFloor keeps the fingertips.
    double max_descent = kNoDescentLimit;
    if (o.max_floor_lift > 0.0 && scene.support_plane()) {
      if (const std::optional<double> travel = TravelToFloorClearance(gripper, scene, *fit, o)) {
        max_descent = std::max(0.0, *travel);
      }
    }
    if (std::optional<IsfResult> seated = SeatOnRoundSection(
            gripper, FingerExtentOf(collision), scene, *fit, o.isf, o.round_seating, max_descent)) {
      fit = *std::move(seated);
    }
  }
  if (fit.ok() && fit->ok() && o.seat_fingers) {
    FingerSeatingOptions seating;
    seating.noise = scene.floor_noise();
    fit = SeatFingers(gripper, scene.pyramid(), *fit, o.isf, seating);
  }
  if (fit.ok()) e.detail = fit->reason;
  if (!fit.ok() || !fit->ok()) {
    e.reason = fit.ok() ? absl::StrCat("isf:", IsfOutcomeName(fit->outcome)) : "isf:error";
    if (!fit.ok()) e.detail = std::string(fit.status().message());
    e.regret = 1.0;
    return e;
  }
  const double fit_term = std::min(1.0, fit->point_to_plane_rms / o.max_point_to_plane_rms);
  GraspCandidate& g = e.grasp;
  g.X_CG = fit->X_CG;
  g.width = fit->width;
  g.fit_error = fit->fit_error;
  g.point_to_plane_rms = fit->point_to_plane_rms;
  g.point_rms = fit->point_rms;
  g.normal_error = fit->normal_error;
  g.coverage = fit->coverage;
  g.correspondences = fit->correspondences;
  g.seed_index = seed.index;
  g.region = seed.region;
  g.approach_C = fit->X_CG.linear().col(2);
  g.approach_distance = o.collision.approach_distance;
  g.pregrasp_width = gripper.ApproachWidth(fit->width, o.collision.pregrasp_clearance);
  g.score = 1.0 / (1.0 + fit->point_to_plane_rms / o.score_rms);
  if (fit->width_at_limit) {
    e.reason = "width_limit";
    e.regret = Regret(1.0, false, false);
    return e;
  }
  const ContactSamples& samples = gripper.contact_samples(0);
  for (int f = 0; f < 2; ++f) {
    const int total = samples.count(f == 0 ? -1 : 1);
    if (fit->touching[static_cast<size_t>(f)] < o.min_finger_coverage * total) {
      e.reason = "low_coverage";
      e.regret = Regret(1.0, false, false);
      return e;
    }
  }
  if (fit->point_to_plane_rms > o.max_point_to_plane_rms) {
    e.reason = "poor_fit";
    e.regret = Regret(1.0, false, false);
    return e;
  }
  // The fit's level-0 pairs, matched once for the squeeze test and the virtual support.
  std::optional<Correspondences> level0;
  auto pairs = [&]() -> const Correspondences& {
    if (!level0) level0 = Level0Pairs(gripper, scene.pyramid(), fit->X_CG, fit->width, o.isf);
    return *level0;
  };
  if (o.max_squeeze_angle > 0.0) {
    const std::optional<double> squeeze = SqueezeAngle(pairs(), gripper.release_sign());
    if (squeeze && *squeeze > o.max_squeeze_angle) {
      e.reason = "squeeze_angle";
      e.regret = Regret(1.0, false, false);
      return e;
    }
  }
  const Eigen::Vector3d p = fit->X_CG.translation();
  if (!scene.InRegion(p)) {
    e.reason = "outside_roi";
    e.regret = Regret(fit_term, false, true);
    return e;
  }
  const double cos_reach = std::cos(o.reach_cone_half_angle);
  if (g.approach_C.dot(o.explorer.pose.approach_axis_C.normalized()) < cos_reach ||
      (o.workspace_C && !o.workspace_C->Contains(p))) {
    g.reachable = false;
    e.reason = "unreachable";
    e.regret = Regret(fit_term, false, true);
    return e;
  }
  CollisionCheckOptions collision_options = o.collision;
  collision_options.contact_allowance = std::max(
      collision_options.contact_allowance, o.noise_allowance_factor * fit->point_to_plane_rms);
  const CollisionVerdict verdict =
      scene.obstacles().Check(collision, fit->X_CG, fit->width, collision_options);
  if (!verdict.collision_free) {
    g.collision_free = false;
    e.reason = absl::StrCat("collision:", verdict.phase, ":", verdict.part);
    e.regret = Regret(fit_term, true, false);
    return e;
  }
  if (o.hidden_half.enabled) {
    const CollisionVerdict hidden =
        CheckHiddenHalf(collision, scene, fit->X_CG, fit->width, o.hidden_half);
    if (!hidden.collision_free) {
      g.collision_free = false;
      e.reason = absl::StrCat("collision:", hidden.phase, ":", hidden.part);
      e.regret = Regret(fit_term, true, false);
      return e;
    }
  }
  if (const BinCollisionChecker* bin = scene.bin_solids(); bin != nullptr) {
    const CollisionVerdict hit = bin->Check(collision.solids(), fit->X_CG, fit->width,
                                            g.pregrasp_width, collision_options.approach_distance);
    if (!hit.collision_free) {
      g.collision_free = false;
      e.reason = absl::StrCat("bin_collision:", hit.phase, ":", hit.part);
      e.regret = Regret(fit_term, true, false);
      return e;
    }
  }
  if (collision_options.approach_margin > 0.0) {
    g.clear_approach = scene.obstacles()
                           .CheckApproach(collision, fit->X_CG, fit->width, collision_options)
                           .collision_free;
  }
  if (scene.virtual_points() > 0) g.virtual_support = VirtualSupport(scene, pairs());
  e.accepted = true;
  e.regret = Regret(fit_term, false, false);
  return e;
}

// One seed: ISF, the fit turned toward the approach axis (as AlignFreeRotation), checked. Keeps
// ISF's fit and its free rotation, and the fit checked, for the family members (tilted or spun),
// which are checked later and only for seeds worth it (FamilyMembers).
struct SeedRun {
  SeedEvaluation aligned;
  std::optional<IsfResult> fit;      ///< ISF's fit, when it has a free rotation.
  std::optional<FreeRotation> free;  ///< Its free rotation.
  std::optional<IsfResult> checked;  ///< The fit Check saw, when spins or slides are on.
  bool on_rim_centre = false;        ///< The fit was moved onto its bore's rim centre.
};

bool Tilting(const PlannerOptions& o) {
  return o.free_rotation_tilt_step > 0.0 && o.free_rotation_max_tilt > 0.0;
}

// Whether the free rotation is about the fit's own approach (turning it spins the grasp).
bool Spins(const FreeRotation& free, const IsfResult& fit, const PlannerOptions& o) {
  return std::abs(free.axis.dot(fit.X_CG.linear().col(2))) >=
         std::cos(o.free_rotation_spin_axis_angle);
}

SeedRun Evaluate(const GripperModel& gripper, const GripperCollisionVolume& collision,
                 const PlanningScene& scene, const PlannerOptions& o, const Seed& seed) {
  SeedRun run;
  absl::StatusOr<IsfResult> fit = RunIsf(gripper, scene.pyramid(), seed.X_CG, seed.width, o.isf);
  if (fit.ok() && fit->ok() && o.align_free_rotation) {
    run.free = FreeRotationOfFit(gripper, scene.pyramid(), *fit, o.isf, o.free_rotation);
  }
  // A groove's free axis across the approach is a shaft's: the fit is turned onto the shaft's
  // axis as the scene shows it (ShaftAxis) before it is aligned and tilted about it, and again
  // after the alignment, whose level-0 polish may pitch it back.
  std::optional<Eigen::Vector3d> shaft;
  if (run.free && o.align_to_shaft_axis && gripper.grip() != GripKind::kInternal &&
      !Spins(*run.free, *fit, o) &&
      std::abs(run.free->axis.normalized().dot(fit->X_CG.linear().col(0))) >=
          std::cos(ShaftAxisOptions{}.max_angle)) {
    shaft = ShaftAxis(scene.pyramid(), *run.free);
  }
  // Turns `f` about the free axis's point so that its direction `along_C` lies on the shaft.
  auto onto_shaft = [&](absl::StatusOr<IsfResult>& f, const Eigen::Vector3d& along_C) {
    if (!shaft || !f.ok() || !f->ok()) return false;
    const Eigen::Vector3d u =
        along_C.dot(*shaft) >= 0.0 ? along_C.normalized() : -along_C.normalized();
    const double angle = std::acos(std::clamp(u.dot(*shaft), -1.0, 1.0));
    if (angle <= o.shaft_axis_min_turn || angle > ShaftAxisOptions{}.max_angle) return false;
    Eigen::Isometry3d turn = Eigen::Isometry3d::Identity();
    turn.linear() = Eigen::Quaterniond::FromTwoVectors(u, *shaft).toRotationMatrix();
    turn.translation() = run.free->point - turn.linear() * run.free->point;
    IsfResult turned =
        RescoreMovedFit(gripper, scene.pyramid(), *f, turn * f->X_CG, f->width, o.isf);
    if (!turned.ok()) return false;
    f = std::move(turned);
    return true;
  };
  if (onto_shaft(fit, run.free ? run.free->axis : Eigen::Vector3d::UnitX()))
    run.free->axis = *shaft;
  if (run.free) {
    absl::StatusOr<std::vector<FreeRotationMember>> aligned =
        TurnAboutFreeRotation(gripper, scene.pyramid(), *fit, *run.free,
                              o.explorer.pose.approach_axis_C, {0.0}, o.isf, o.free_rotation);
    // With spins on, a free axis along the approach is left to them (its tilts would be spins).
    if (Tilting(o) && !(o.free_rotation_spin_step > 0.0 && Spins(*run.free, *fit, o))) {
      run.fit = *fit;
    }
    if (!aligned.ok()) {
      fit = aligned.status();
    } else if (!aligned->empty()) {
      fit = std::move(aligned->front().fit);
      if (fit.ok()) onto_shaft(fit, fit->X_CG.linear().col(0));
    }
  }
  // Blades in a small bore or a washer's are centred on its rim, the measured edge of the face
  // around it.
  if (o.centre_on_bore_rim && gripper.grip() == GripKind::kInternal && fit.ok() && fit->ok()) {
    if (const std::optional<BoreRim> rim = RimCentre(
            scene.pyramid(), fit->X_CG, 0.5 * fit->width,
            gripper.contact_samples(0).p_GP.row(2).maxCoeff(), {.search = o.bore_rim_search})) {
      // Opened no wider than the rim less the clearance: blades stop at the wall. A rim the
      // jaw cannot open to (or close inside) is no grasp for it.
      const double rim_width = 2.0 * (rim->radius - o.bore_rim_clearance);
      if (rim_width > gripper.max_width() || rim_width < gripper.min_width()) {
        run.aligned.reason = "width_limit";
        run.aligned.detail = absl::StrCat("the bore's rim is ", 2e3 * rim->radius,
                                          " mm across, outside the jaw's range");
        run.aligned.regret = 1.0;
        return run;
      }
      // Onto the bore's axis (ISF keeps the width within the stroke).
      IsfResult moved = RescoreMovedFit(gripper, scene.pyramid(), *fit, rim->X_CG,
                                        std::min(fit->width, rim_width), o.isf);
      if (moved.ok()) {
        fit = std::move(moved);
        run.on_rim_centre = true;
        run.fit.reset();  // Its tilted members would stand where ISF's fit did, off the rim.
      }
    }
    // Without its rim the fit stands on virtual walls alone, which a small bore's sampling puts
    // off its axis (fits on them stood 0.5-1.0 mm off a simulated gear bore's, and 6 of their 51
    // grasps passed).
    if (!run.on_rim_centre) {
      run.aligned.reason = "no_bore_rim";
      run.aligned.detail = "no rim of a bore seen around the fitted blades";
      run.aligned.regret = 1.0;
      return run;
    }
  }
  if ((o.free_rotation_spin_step > 0.0 || o.free_translation_slide_step > 0.0 ||
       o.collision_tilt_step > 0.0) &&
      fit.ok() && fit->ok()) {
    run.checked = *fit;
  }
  run.aligned = Check(gripper, collision, scene, o, seed, std::move(fit));
  return run;
}

// Whether a seed's family members may add a grasp: its aligned fit gave a new grasp, or fitted
// well and failed only on a collision or the reach, which another approach may avoid. Members
// are the aligned fit turned: where it fits poorly, so do they. Seeds whose aligned fit was a
// duplicate are left out to save the checks (checking them too, with polishing, gave 14 / 14 /
// 15 parts with >= 10 grasps over plan seeds 1-3 instead of 14 / 12 / 12, but 84.7 % passing
// instead of 86.7 %, and tripled BM_PlanSingleObject).
bool WorthFamily(const SeedRun& run, bool new_grasp) {
  if (!run.fit && !run.checked) return false;
  if (run.aligned.accepted) return new_grasp;
  return !run.aligned.grasp.collision_free || !run.aligned.grasp.reachable;
}

// A fit turned about its own jaw axis (y_G) through its grasp point by ±step, ±2·step, ... up
// to collision_tilt_max, each re-scored where it then stands (Plan turns the step off for
// fingertips other than flat pads). Not TurnAboutFreeRotation: that first turns the fit toward
// the approach axis and polishes it there.
std::vector<FreeRotationMember> CollisionTilts(const GripperModel& gripper,
                                               const PlanningScene& scene, const PlannerOptions& o,
                                               const IsfResult& fit) {
  std::vector<FreeRotationMember> turned;
  if (!(o.collision_tilt_step > 0.0)) return turned;
  for (double t = o.collision_tilt_step; t <= o.collision_tilt_max + 1e-9;
       t += o.collision_tilt_step) {
    for (const double tilt : {t, -t}) {
      Eigen::Isometry3d X_CG = fit.X_CG;
      X_CG.linear() =
          fit.X_CG.linear() * Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()).toRotationMatrix();
      IsfResult moved = RescoreMovedFit(gripper, scene.pyramid(), fit, X_CG, fit.width, o.isf);
      if (moved.ok()) turned.push_back({.tilt = tilt, .fit = std::move(moved)});
    }
  }
  return turned;
}

// The family members of a seed's fit, each checked:
// - tilted: ISF's fit turned about its free rotation (not along the approach) by ±step,
//   ±2·step, ... up to max_tilt from the aligned orientation;
// - spun: the checked fit turned about the bin's approach axis through the grasp point by step,
//   2·step, ... over a half turn, kept where Check passes it. No stiffness test: on a ring held
//   from inside, the estimated normals of a 16 mm bore made the spin look as stiff as a tilt
//   (ratio 0.41 against 0.15);
// - turned off an obstacle: a flat-pad fit whose gripper collided, turned about its own jaw
//   axis through its grasp point by ±collision_tilt_step, ±2·step, ... (CollisionTilts);
// - slid: the checked fit moved along its free translations (below), and with
//   tilt_slid_members each slid copy that passes tilted as the fit is, about the same free axis
//   moved with it.
std::vector<SeedEvaluation> FamilyMembers(const GripperModel& gripper,
                                          const GripperCollisionVolume& collision,
                                          const PlanningScene& scene, const PlannerOptions& o,
                                          const Seed& seed, const SeedRun& run) {
  std::vector<SeedEvaluation> members;
  auto check = [&](const IsfResult& fit, const FreeRotation& free, const std::vector<double>& turns,
                   const FreeRotationOptions& options) {
    absl::StatusOr<std::vector<FreeRotationMember>> family =
        TurnAboutFreeRotation(gripper, scene.pyramid(), fit, free, o.explorer.pose.approach_axis_C,
                              turns, o.isf, options);
    if (!family.ok()) return;
    for (FreeRotationMember& member : *family) {
      members.push_back(Check(gripper, collision, scene, o, seed, std::move(member.fit)));
      members.back().grasp.family_tilt = member.tilt;
    }
  };
  std::vector<double> tilts;
  for (double t = o.free_rotation_tilt_step; Tilting(o) && t <= o.free_rotation_max_tilt + 1e-9;
       t += o.free_rotation_tilt_step) {
    tilts.push_back(t);
    tilts.push_back(-t);
  }
  if (run.fit && run.free) check(*run.fit, *run.free, tilts, o.free_rotation);
  if (run.checked && o.free_rotation_spin_step > 0.0) {
    std::vector<double> spins;
    const double turn = o.symmetric_fingers ? std::numbers::pi : 2.0 * std::numbers::pi;
    for (double t = o.free_rotation_spin_step; t < turn - 0.5 * o.free_rotation_spin_step;
         t += o.free_rotation_spin_step) {
      spins.push_back(t);
    }
    FreeRotation approach{.axis = o.explorer.pose.approach_axis_C.normalized(),
                          .point = run.checked->X_CG.translation()};
    // Blades in a bore are spun about the bore's axis, not about their own grasp point.
    if (o.spin_about_bore_centre && gripper.grip() == GripKind::kInternal && !run.on_rim_centre) {
      const Eigen::Matrix3Xd& p_GP = gripper.contact_samples(0).p_GP;
      if (const std::optional<Eigen::Vector3d> centre =
              BoreCentre(scene.pyramid(), run.checked->X_CG, 0.5 * run.checked->width,
                         p_GP.row(2).minCoeff(), p_GP.row(2).maxCoeff())) {
        approach.point = *centre;
      }
    }
    // The fit error's normal term follows which estimated normals a turned finger meets: on a
    // 16 mm nut bore the spun members' errors were 1.7-12x the original's at 76-100 % coverage.
    // Check's own limits (RMS, coverage, collision) judge them instead; the score ranks them.
    FreeRotationOptions any_error = o.free_rotation;
    any_error.max_error_growth = std::numeric_limits<double>::infinity();
    check(*run.checked, approach, spins, any_error);
  }
  // A fit that collided (with the scene or the bin model) is turned off the obstacle. Only
  // after palm or wrist hits would cost less (beside a wall, where every fit collides, plans
  // took 3-15 % longer instead of 20-45 %) but lost the flat bar's 10 grasps on scene seed 15.
  if (run.checked && !run.aligned.accepted && !run.aligned.grasp.collision_free) {
    for (FreeRotationMember& turned : CollisionTilts(gripper, scene, o, *run.checked)) {
      members.push_back(Check(gripper, collision, scene, o, seed, std::move(turned.fit)));
      members.back().grasp.family_tilt = turned.tilt;
    }
  }
  // Slides only for a fit that was itself a new grasp: slid copies of a fit that collided gave
  // 15 passing of 33 on the default gripper's parts (plan seeds 1-3), of accepted fits 142 of 154.
  if (run.checked && o.free_translation_slide_step > 0.0 && run.aligned.accepted) {
    const IsfResult& fit = *run.checked;
    std::vector<Eigen::Vector3d> offsets;
    for (const Eigen::Vector3d& d :
         FreeTranslationsOfFit(gripper, scene.pyramid(), fit, o.isf, o.free_translation)) {
      if (std::abs(d.dot(fit.X_CG.linear().col(2))) >=
          std::cos(o.free_translation_approach_angle)) {
        continue;
      }
      for (double s = o.free_translation_slide_step; s <= o.free_translation_max_slide + 1e-9;
           s += o.free_translation_slide_step) {
        offsets.push_back(s * d);
        offsets.push_back(-s * d);
      }
    }
    for (SlidFit& member : SlideFit(gripper, scene.pyramid(), fit, offsets, o.isf)) {
      if (member.fit.coverage < o.free_translation_min_coverage * fit.coverage ||
          member.fit.point_to_plane_rms >
              std::max(o.free_translation_max_rms_growth * fit.point_to_plane_rms,
                       o.free_translation_min_rms_bound)) {
        continue;
      }
      const bool tilt_it = o.tilt_slid_members && run.fit && run.free && !tilts.empty();
      std::optional<IsfResult> slid;
      if (tilt_it) slid = member.fit;
      members.push_back(Check(gripper, collision, scene, o, seed, std::move(member.fit)));
      members.back().grasp.family_slide = member.offset.norm();
      if (tilt_it && members.back().accepted) {
        FreeRotation moved = *run.free;
        moved.point += member.offset;
        const size_t first = members.size();
        check(*slid, moved, tilts, o.free_rotation);
        for (size_t i = first; i < members.size(); ++i) {
          members[i].grasp.family_slide = member.offset.norm();
        }
      }
    }
  }
  return members;
}

bool SameGrasp(const GraspCandidate& a, const GraspCandidate& b, const PlannerOptions& o) {
  if ((a.X_CG.translation() - b.X_CG.translation()).norm() > o.dedup_distance) return false;
  const Eigen::Matrix3d R = a.X_CG.linear().transpose() * b.X_CG.linear();
  double angle = Eigen::AngleAxisd(R).angle();
  if (o.symmetric_fingers) {
    const Eigen::Matrix3d flipped =
        R * Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    angle = std::min(angle, Eigen::AngleAxisd(flipped).angle());
  }
  return angle <= o.dedup_angle;
}

std::string Describe(const std::string& reason) {
  if (reason.rfind("isf:", 0) == 0) return "ISF lost the surface (" + reason.substr(4) + ")";
  if (reason == "width_limit") return "the parts are wider or thinner than the jaw's stroke";
  if (reason == "low_coverage") return "too little of the fingertips touches the surface";
  if (reason == "poor_fit") return "the fingertips do not fit the surface closely enough";
  if (reason == "squeeze_angle") return "the fingers would squeeze the part out of the jaw";
  if (reason == "outside_roi") return "fits fall outside the region of interest";
  if (reason == "unreachable") return "fits lie outside the approach cone or workspace";
  if (reason.rfind("collision:", 0) == 0) return "every fit collides (" + reason.substr(10) + ")";
  if (reason.rfind("bin_collision:", 0) == 0) {
    return "every fit hits the bin (" + reason.substr(14) + ")";
  }
  return reason;
}

}  // namespace

absl::Status Validate(const PlannerOptions& o) {
  if (o.max_grasps < 1)
    return absl::InvalidArgumentError(absl::StrCat("max_grasps must be >= 1, got ", o.max_grasps));
  if (o.max_isf_runs < 1)
    return absl::InvalidArgumentError(
        absl::StrCat("max_isf_runs must be >= 1, got ", o.max_isf_runs));
  if (o.short_list_isf_runs < 0) {
    return absl::InvalidArgumentError(
        absl::StrCat("short_list_isf_runs must be >= 0, got ", o.short_list_isf_runs));
  }
  if (!(o.score_rms > 0.0))
    return absl::InvalidArgumentError(absl::StrCat("score_rms must be > 0 m, got ", o.score_rms));
  if (!(o.collision.approach_margin >= 0.0))
    return absl::InvalidArgumentError(absl::StrCat("collision.approach_margin must be >= 0 m, got ",
                                                   o.collision.approach_margin));
  if (absl::Status s = Validate(o.hidden_half); !s.ok()) return s;
  if (absl::Status s = Validate(o.round_seating); !s.ok()) return s;
  if (o.batch_size < 1 || o.batch_size > 256) {
    return absl::InvalidArgumentError(
        absl::StrCat("batch_size must be in [1, 256], got ", o.batch_size));
  }
  if (!(o.skip_seeds_near_grasps >= 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("skip_seeds_near_grasps must be >= 0, got ", o.skip_seeds_near_grasps));
  }
  if (!(o.free_rotation_tilt_step >= 0.0) || !(o.free_rotation_max_tilt >= 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("free_rotation_tilt_step and free_rotation_max_tilt must be >= 0, got ",
                     o.free_rotation_tilt_step, " and ", o.free_rotation_max_tilt));
  }
  if (!(o.free_translation_slide_step >= 0.0) || !(o.free_translation_max_slide >= 0.0) ||
      !(o.free_translation_min_coverage >= 0.0 && o.free_translation_min_coverage <= 1.0) ||
      !(o.free_translation_max_rms_growth >= 1.0) ||
      !(o.free_translation.max_ratio >= 0.0 && o.free_translation.max_ratio <= 1.0) ||
      !(o.free_translation_approach_angle >= 0.0 &&
        o.free_translation_approach_angle <= 0.5 * std::numbers::pi)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "free_translation_slide_step and free_translation_max_slide must be >= 0, "
        "free_translation_min_coverage and free_translation.max_ratio in [0, 1], "
        "free_translation_max_rms_growth >= 1, free_translation_approach_angle in [0, pi/2], got ",
        o.free_translation_slide_step, ", ", o.free_translation_max_slide, ", ",
        o.free_translation_min_coverage, ", ", o.free_translation.max_ratio, ", ",
        o.free_translation_max_rms_growth, " and ", o.free_translation_approach_angle));
  }
  if (!(o.max_squeeze_angle >= 0.0 && o.max_squeeze_angle <= std::numbers::pi)) {
    return absl::InvalidArgumentError(
        absl::StrCat("max_squeeze_angle must be in [0, pi] rad, got ", o.max_squeeze_angle));
  }
  if (!(o.free_translation_min_rms_bound >= 0.0)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "free_translation_min_rms_bound must be >= 0 m, got ", o.free_translation_min_rms_bound));
  }
  if (!(o.free_rotation_spin_step >= 0.0) || !(o.free_rotation_spin_axis_angle >= 0.0) ||
      !(o.free_rotation_spin_axis_angle <= 0.5 * std::numbers::pi)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "free_rotation_spin_step must be >= 0 and free_rotation_spin_axis_angle in [0, pi/2], "
        "got ",
        o.free_rotation_spin_step, " and ", o.free_rotation_spin_axis_angle));
  }
  if (!(o.collision_tilt_step >= 0.0) || !(o.collision_tilt_max >= 0.0) ||
      !(o.collision_tilt_max <= 0.5 * std::numbers::pi)) {
    return absl::InvalidArgumentError(
        absl::StrCat("collision_tilt_step must be >= 0 and collision_tilt_max in [0, pi/2] rad, "
                     "got ",
                     o.collision_tilt_step, " and ", o.collision_tilt_max));
  }
  if (!(o.time_budget_s > 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("time_budget_s must be > 0, got ", o.time_budget_s));
  }
  if (!(o.min_finger_coverage >= 0.0 && o.min_finger_coverage <= 1.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("min_finger_coverage must be in [0, 1], got ", o.min_finger_coverage));
  }
  if (!(o.max_point_to_plane_rms > 0.0)) {
    return absl::InvalidArgumentError(
        absl::StrCat("max_point_to_plane_rms must be > 0, got ", o.max_point_to_plane_rms));
  }
  if (!(o.explorer.pose.approach_axis_C.norm() > 1e-9) ||
      !o.explorer.pose.approach_axis_C.allFinite()) {
    return absl::InvalidArgumentError("approach axis must be a finite non-zero vector");
  }
  if (!(o.collision.approach_distance >= 0.0) || o.collision.closing_steps < 0) {
    return absl::InvalidArgumentError("collision.approach_distance and closing_steps must be >= 0");
  }
  FITGRASP_RETURN_IF_ERROR(Validate(o.isf));
  FITGRASP_RETURN_IF_ERROR(Validate(o.pad_alignment));
  return Validate(o.scene);
}

absl::StatusOr<PlanResult> GraspPlanner::Plan(const GripperModel& gripper,
                                              const GripperCollisionVolume& collision,
                                              const PlanRequest& request,
                                              const GraspCallback& on_grasp,
                                              const PlanControl& control,
                                              Explorer* explorer) const {
  FITGRASP_RETURN_IF_ERROR(Validate(request.options));
  PlannerOptions o = request.options;
  // A tool set's settings reach every gripper in it: fingertips that are not flat pads keep
  // their fits as ISF left them and are not turned off obstacles about their jaw axis.
  const bool flat_pads = HasFlatPads(gripper);
  o.align_pads = o.align_pads && flat_pads;
  if (!flat_pads) o.collision_tilt_step = 0.0;
  Clock::time_point deadline = control.start + std::chrono::duration_cast<Clock::duration>(
                                                   std::chrono::duration<double>(o.time_budget_s));
  if (control.deadline) deadline = std::min(deadline, *control.deadline);
  auto cancelled = [&] { return control.cancel != nullptr && control.cancel->load(); };

  absl::StatusOr<PlanningScene> built =
      PlanningScene::Build(request.cloud, request.roi_C, request.bin, o.scene, pool_);
  if (absl::IsNotFound(built.status())) {
    // An empty bin: zero grasps and the reason, so a cell can tell "refill" from a failure.
    PlanResult empty;
    empty.explorer = explorer != nullptr ? explorer->name() : BaselineExplorer().name();
    empty.stop_reason = "empty_bin";
    empty.input_points = request.cloud.size();
    empty.no_grasp_reason = std::string(built.status().message());
    empty.total_ms = Ms(control.start, Clock::now());
    return empty;
  }
  if (!built.ok()) return built.status();
  const PlanningScene scene = *std::move(built);
  if (cancelled()) return absl::CancelledError("plan cancelled while preparing the scene");
  if (o.approach_from_support) {
    if (request.bin) {
      o.explorer.pose.approach_axis_C = -request.bin->X_CB.linear().col(2);
    } else if (const auto& floor = scene.support_plane()) {
      // Into the table (its normal points toward the sensor).
      o.explorer.pose.approach_axis_C = -floor->normal;
    }
  }
  BaselineExplorer baseline(o.explorer);
  Explorer* ex = explorer != nullptr ? explorer : &baseline;
  FITGRASP_RETURN_IF_ERROR(
      ex->Start(scene, gripper.initial_width(), gripper.fingertip_extent(), request.seed));

  PlanResult result;
  result.explorer = ex->name();
  result.input_points = scene.input_points();
  result.scene_points = scene.cloud().size();
  result.prepare_ms = scene.prepare_ms();
  result.prepare_times = scene.times();
  std::vector<GraspCandidate> accepted;
  int proposed = 0;
  int run_budget = o.max_isf_runs;
  // Short of max_grasps at the end of the budget: go on to the short-list budget, once.
  const auto extend_budget = [&] {
    if (run_budget >= o.short_list_isf_runs) return false;
    run_budget = o.short_list_isf_runs;
    result.short_list_runs = true;
    return true;
  };
  result.stop_reason = "isf_budget";
  while (true) {
    if (static_cast<int>(accepted.size()) >= o.max_grasps) {
      result.stop_reason = "max_grasps";
      break;
    }
    if (result.isf_runs >= run_budget && !extend_budget()) break;
    if (cancelled()) {
      result.stop_reason = "cancelled";
      break;
    }
    if (Clock::now() >= deadline) {
      result.stop_reason =
          control.deadline && *control.deadline <= deadline ? "deadline" : "time_budget";
      break;
    }
    std::vector<Seed> seeds = ex->Propose(std::min(o.batch_size, run_budget - result.isf_runs));
    if (seeds.empty()) {
      result.stop_reason = "explorer_exhausted";
      break;
    }
    proposed += static_cast<int>(seeds.size());
    if (o.skip_seeds_near_grasps > 0.0 && !accepted.empty()) {
      // A seed starting on an accepted grasp converges back onto it (a duplicate): tell the
      // explorer as if it had, and spend the ISF run elsewhere.
      const double r2 = o.skip_seeds_near_grasps * o.skip_seeds_near_grasps;
      std::erase_if(seeds, [&](const Seed& seed) {
        const bool near = std::any_of(accepted.begin(), accepted.end(), [&](const auto& a) {
          return (a.X_CG.translation() - seed.X_CG.translation()).squaredNorm() < r2;
        });
        if (near) {
          ++result.skipped_seeds;
          ex->Report(seed, kDuplicateRegret);
        }
        return near;
      });
      if (seeds.empty()) {
        if (proposed >= kMaxProposalsPerRun * run_budget && !extend_budget()) {
          result.stop_reason = "explorer_exhausted";
          break;
        }
        continue;
      }
    }
    std::vector<SeedRun> runs(seeds.size());
    std::vector<char> skipped(seeds.size(), 0);
    auto run = [&](int i) {
      if (cancelled()) {
        skipped[static_cast<size_t>(i)] = 1;
        return;
      }
      runs[static_cast<size_t>(i)] =
          Evaluate(gripper, collision, scene, o, seeds[static_cast<size_t>(i)]);
    };
    auto parallel = [&](int n, const std::function<void(int)>& f) {
      if (pool_ != nullptr) {
        pool_->ParallelFor(n, f);
      } else {
        for (int i = 0; i < n; ++i) f(i);
      }
    };
    parallel(static_cast<int>(seeds.size()), run);
    // Offers `e` as a grasp; returns the regret it earns (1 when it is not a new grasp).
    auto offer = [&](SeedEvaluation& e) -> double {
      const bool duplicate =
          std::any_of(accepted.begin(), accepted.end(),
                      [&](const GraspCandidate& a) { return SameGrasp(a, e.grasp, o); });
      if (duplicate) return -1.0;
      const int from_region = static_cast<int>(
          std::count_if(accepted.begin(), accepted.end(),
                        [&](const GraspCandidate& a) { return a.region == e.grasp.region; }));
      const double regret = std::min(1.0, e.regret + o.region_saturation * from_region);
      if (static_cast<int>(accepted.size()) >= o.max_grasps) return regret;
      e.grasp.found_after_s = std::chrono::duration<double>(Clock::now() - control.start).count();
      if (result.first_grasp_ms < 0) result.first_grasp_ms = Ms(control.start, Clock::now());
      accepted.push_back(e.grasp);
      if (on_grasp) on_grasp(accepted.back());
      return regret;
    };
    // Accept in seed order: identical seeds give identical output on any pool. First the
    // aligned fits, then the tilted members of the seeds worth it.
    std::vector<double> regrets(seeds.size(), 1.0);
    std::vector<int> tilt;                            // Seeds whose tilted members are checked.
    std::vector<size_t> outcome_of(seeds.size(), 0);  // Index into result.seed_outcomes.
    for (size_t i = 0; i < seeds.size(); ++i) {
      if (skipped[i]) continue;
      ++result.isf_runs;
      SeedEvaluation& e = runs[i].aligned;
      bool new_grasp = false;
      std::string verdict = "accepted";
      if (!e.accepted) {
        regrets[i] = e.regret;
        ++result.rejections[e.reason];
        verdict = e.reason;
      } else if (const double r = offer(e); r < 0.0) {
        ++result.duplicates;
        regrets[i] = std::min(1.0, e.regret + 0.25);  // Like kDuplicateRegret.
        verdict = "duplicate";
      } else {
        regrets[i] = r;
        new_grasp = true;
      }
      if (request.record_seeds) {
        outcome_of[i] = result.seed_outcomes.size();
        result.seed_outcomes.push_back({.seed = seeds[i],
                                        .verdict = std::move(verdict),
                                        .detail = e.detail,
                                        .fitted = e.reason.rfind("isf:", 0) != 0,
                                        .fit = e.grasp});
      }
      if (WorthFamily(runs[i], new_grasp)) tilt.push_back(static_cast<int>(i));
    }
    std::vector<std::vector<SeedEvaluation>> tilted(seeds.size());
    if (static_cast<int>(accepted.size()) < o.max_grasps && !tilt.empty() &&
        Clock::now() < deadline) {
      parallel(static_cast<int>(tilt.size()), [&](int k) {
        const size_t i = static_cast<size_t>(tilt[static_cast<size_t>(k)]);
        if (!cancelled()) {
          tilted[i] = FamilyMembers(gripper, collision, scene, o, seeds[i], runs[i]);
        }
      });
    }
    for (size_t i = 0; i < seeds.size(); ++i) {
      if (skipped[i]) continue;
      for (SeedEvaluation& member : tilted[i]) {
        if (!member.accepted || static_cast<int>(accepted.size()) >= o.max_grasps) continue;
        const size_t before = accepted.size();
        const double r = offer(member);
        if (accepted.size() > before) {
          ++result.tilted_grasps;
          regrets[i] = std::min(regrets[i], r);
          if (request.record_seeds) ++result.seed_outcomes[outcome_of[i]].family_accepted;
        }
      }
      ex->Report(seeds[i], regrets[i]);
    }
  }
  std::stable_sort(accepted.begin(), accepted.end(),
                   [](const GraspCandidate& a, const GraspCandidate& b) {
                     if (a.clear_approach != b.clear_approach) return a.clear_approach;
                     return a.score > b.score;
                   });
  for (size_t i = 0; i < accepted.size(); ++i) accepted[i].rank = static_cast<int>(i);
  result.grasps = std::move(accepted);
  if (result.grasps.empty()) {
    // The most common reason among the fits that got furthest: a fit that converged and then
    // failed a check says more about the scene than the many seeds that never found a surface.
    const auto by_count = [](const auto& a, const auto& b) { return a.second < b.second; };
    std::map<std::string, int> converged;
    int lost = 0;
    for (const auto& [reason, count] : result.rejections) {
      if (reason.rfind("isf:", 0) == 0) {
        lost += count;
      } else {
        converged[reason] = count;
      }
    }
    const std::map<std::string, int>& pool = converged.empty() ? result.rejections : converged;
    auto most = std::max_element(pool.begin(), pool.end(), by_count);
    if (most == pool.end()) {
      result.no_grasp_reason =
          result.isf_runs == 0 &&
                  (result.stop_reason == "time_budget" || result.stop_reason == "deadline")
              ? absl::StrCat("no ISF run started: scene preparation took ",
                             static_cast<int>(result.prepare_ms), " ms of the ",
                             static_cast<int>(o.time_budget_s * 1e3),
                             " ms budget (try --roi, a coarser scene_voxel or a larger budget)")
              : "no seed was evaluated (" + result.stop_reason + ")";
    } else {
      result.no_grasp_reason =
          absl::StrCat("no grasp found in ", result.isf_runs, " ISF runs: ", Describe(most->first),
                       " (", most->second, " runs)");
      if (!converged.empty() && lost > 0) {
        absl::StrAppend(&result.no_grasp_reason, "; ", lost, " more runs lost the surface");
      }
    }
  }
  result.total_ms = Ms(control.start, Clock::now());
  return result;
}

}  // namespace fitgrasp
