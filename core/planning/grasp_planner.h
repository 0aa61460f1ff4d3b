#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"

#include "core/common/thread_pool.h"
#include "core/fitting/free_rotation.h"
#include "core/fitting/free_translation.h"
#include "core/fitting/isf.h"
#include "core/gripper/gripper_model.h"
#include "core/planning/baseline_explorer.h"
#include "core/planning/bin_model.h"
#include "core/planning/explorer.h"
#include "core/planning/grasp_candidate.h"
#include "core/planning/grasp_collision_checker.h"
#include "core/planning/hidden_half.h"
#include "core/planning/pad_alignment.h"
#include "core/planning/planning_scene.h"
#include "core/planning/round_seating.h"

namespace fitgrasp {

/// Planner options; every field has a default and is validated once per request.
struct PlannerOptions {
  int max_grasps = 10;     ///< Stop after this many accepted, distinct grasps (>= 1).
  int max_isf_runs = 200;  ///< Seed budget (guided-sampling samples), >= 1.
  /// Past the paper: a plan still short of max_grasps after max_isf_runs goes on up to this many
  /// ISF runs in all (<= max_isf_runs: stop at max_isf_runs). A part that gives few fits often
  /// needs more starts than the guided sampling's first 200 to find its few poses, while a part
  /// that gives its grasps early never pays for them: the tool set on the 58 (drop, plan seed,
  /// part) runs of the single-part grid short of 10 grasps, 207 → 332 grasps, 13 of them
  /// reaching 10 (docs/planner.md). A tool set asks for them only when its merged list is short
  /// (PlanWithToolSet).
  int short_list_isf_runs = 600;
  /// Seeds evaluated per round of guided sampling. Fixed (not the thread count) so that one seed
  /// gives one output on any machine.
  int batch_size = 4;
  double time_budget_s = 2.0;  ///< Planning stops this long after the request started.
  /// Accept: width strictly inside [d_min, d_max], at least this fraction of each finger's
  /// contact samples in contact, and a point-to-plane RMS at most max_point_to_plane_rms.
  double min_finger_coverage = 0.15;
  double max_point_to_plane_rms = 0.0015;  ///< Metres.
  /// Reject fits whose squeeze leaves their contact surfaces by more than this (SqueezeAngle of
  /// the level-0 pairs, rad; reason `squeeze_angle`); 0 = off. For pads: two flat patches hold
  /// by friction only, and the ground truth's μ = 0.4 allows atan(0.4) = 21.8°. Off by default:
  /// a groove's pairs lie on the upper half of a shaft that the cameras see, whose mean normal
  /// tilts up by up to 45°; every groove grasp failed it (docs/planner.md). grippers/plate sets
  /// 0.38 rad.
  double max_squeeze_angle = 0.0;
  /// Reachability: approach within this angle of the approach axis (rad, 60°), and the grasp
  /// point inside `workspace_C` when given.
  double reach_cone_half_angle = 1.0471975511965976;
  std::optional<AlignedBox> workspace_C = std::nullopt;
  /// Two grasps closer than this (m and rad) are the same grasp; the later one is dropped.
  double dedup_distance = 0.005;
  double dedup_angle = 0.2617993877991494;  ///< 15°.
  /// Seeds starting closer than this to an accepted grasp's origin are skipped (they converge
  /// back onto it), metres; 0 runs every seed.
  double skip_seeds_near_grasps = 0.005;
  /// Fingers are mirror images: a grasp turned by π about its approach axis is the same grasp.
  bool symmetric_fingers = true;
  /// Point-to-plane RMS at which the score is 0.5 (score = 1 / (1 + rms / score_rms)), m. The
  /// score ranks grasps by how closely the fingertips lie on the cloud, not by ISF's fit error
  /// (which also weighs normals): on 40 single-part scenes over plan seeds 1-3 the top-ranked
  /// grasp passed ground truth for 93 of 99 parts with a grasp ranked by fit error, 96 by RMS.
  double score_rms = 0.0005;
  /// Turn fits with a free rotation (round parts in grooves) toward the approach axis
  /// (AlignFreeRotation) before checking them.
  bool align_free_rotation = true;
  /// Past the paper: ISF ignores the floor, so a fit can put the fingertips into it. With a
  /// support plane, a fit whose fingertips come closer than floor_clearance to it is backed off
  /// along its approach (at most max_floor_lift) and scored where it then stands.
  double floor_clearance = 0.0015;  ///< Metres.
  /// ... and at least this many times the floor's measured depth noise (PlanningScene::
  /// floor_noise): fingertips lowered to 1.5 mm above a floor with σ = 0.9 mm noise touched
  /// three of its points and failed the approach check (flat pads beside a 16 mm square bar).
  double floor_clearance_sigmas = 0.0;
  double max_floor_lift = 0.006;  ///< Metres; 0 disables the lift.
  /// Move each finger out to where it touches the surface after fitting (SeatFingers). Off by
  /// default; the shipped grippers' YAML turns it on for the pads (they sink into round parts:
  /// a 20 mm spacer gave 7 grasps, none passing, without it; 6 of 6 pass with it) and for the
  /// groove gripper (a round groove on a hexagon bar sinks in past the bar's corners: 20 of 30
  /// grasps passed over plan seeds 1-3 without it, 29 of 30 with it). BM_PlanSingleObject
  /// takes 19.2-20.5 ms without it, 21.2-22.3 ms with it (medians, two runs).
  bool seat_fingers = false;
  /// Seat an external grip centred on the round section the points between its fingers fit
  /// (SeatOnRoundSection), no lower than the floor clearance allows, before SeatFingers. Off by
  /// default; grippers/default and pin turn it on: their twelve parts with their own grippers,
  /// scene seeds 11 / 14 / 15 / 17 x plan seeds 1-3, 1238 -> 1270 of 1407 grasps passing
  /// (docs/planner.md, fortieth entry).
  bool seat_on_round_section = false;
  RoundSeatingOptions round_seating = {};
  /// Turn flat pads parallel to the least-squares planes of the faces under them after fitting,
  /// before seating (AlignPadsToFaces; grippers without flat pads are left as they are). Off by
  /// default; grippers/flat_pad, thin_pad and plate turn it on (their parts on the 40
  /// single-object scenes, scene seeds 11 / 12 / 13, plan seed 1: docs/planner.md).
  bool align_pads = false;
  PadAlignmentOptions pad_alignment = {};
  FreeRotationOptions free_rotation = {};
  /// Past the paper: a fit with a free rotation (a shaft in a groove) is a family of equally
  /// good grasps. Besides the aligned member, the planner checks members tilted about the free
  /// axis by ±step, ±2·step, ... up to max_tilt (rad; step 0 = aligned member only), and keeps
  /// each that passes as a grasp of its own: the robot gets other approaches to the same fit
  /// when the upright one is blocked or out of its reach. The step should exceed dedup_angle.
  double free_rotation_tilt_step = 0.3490658503988659;  ///< 20°.
  double free_rotation_max_tilt = 0.6981317007977318;   ///< 40°.
  /// Spun family members: every checked fit is also turned about the bin's approach axis
  /// through its grasp point by step, 2·step, ... over a half turn (a full one with asymmetric
  /// fingers), rad; 0 = none. Blades in a ring's bore hold at any angle about it. The step
  /// should exceed dedup_angle (18° gives 10 grasps per fit). Off by default: on the 40
  /// single-object scenes with their shipped external grippers, 18° spins left 14 parts with
  /// >= 10 grasps and passed 185 / 207 (off: 186 / 207) at up to twice the planning time;
  /// grippers/bore turns it on.
  double free_rotation_spin_step = 0.0;
  /// Past the paper: a flat-pad fit whose gripper collides is also checked turned about its own
  /// jaw axis (the pads' normal), through its grasp point, by ±step, ±2·step, ... up to
  /// collision_tilt_max, rad (step 0 = off). The pads stay on their faces' planes; the palm
  /// and wrist lean away: an upright 50 x 70 mm palm meets a bin wall over any grasp point
  /// closer to it than 25 mm, and turned 20° its lower edge on the wall's side comes within 8 mm
  /// of the grasp point. Groove and blade fingertips are left out: turned about the jaw axis, a
  /// groove leaves its shaft's axis and sinks in (1.0-1.9 mm into the clevis pin and bolts beside a
  /// wall), and blades stay within their 5° reach cone. Simulated single parts, ten-gripper tool
  /// set: scene seeds 12 / 14 / 15 / 16, 23 / 34 / 33 / 11 parts with >= 10 grasps -> 24 / 35 /
  /// 34 / 12 (docs/planner.md, thirty-first entry).
  double collision_tilt_step = 0.17453292519943295;  ///< 10°.
  double collision_tilt_max = 0.5235987755982988;    ///< 30°.
  /// With spins on, a fit whose free axis lies within this of its own approach gets no tilted
  /// members (turning about that axis would only spin it).
  double free_rotation_spin_axis_angle = 0.5235987755982988;  ///< 30°.
  /// An external grip whose fit leaves a rotation free across the approach along x_G (a shaft
  /// in a groove) is turned onto the shaft's axis as the scene's normals show it (ShaftAxis),
  /// before and after the alignment, when that differs by more than shaft_axis_min_turn (rad,
  /// 0.5°). Off by default; the groove grippers (grippers/default, grippers/pin) turn it on:
  /// the 20 mm shaft passed 30 of 30 grasps over plan seeds 1-3 instead of 22 (docs/planner.md).
  bool align_to_shaft_axis = false;
  double shaft_axis_min_turn = 0.008726646259971648;
  /// An internal grip's blades are spun about the axis of the bore they stand in (BoreCentre,
  /// fitted to the scene's wall points) rather than about their grasp point, when it is found.
  bool spin_about_bore_centre = true;
  /// An internal grip's fit is moved across the approach onto the centre of its bore's rim (
  /// RimCentre, the measured edge of the face around the bore) before it is checked, and then
  /// spun about that axis. Off by default; grippers/bore, grippers/small_bore and grippers/washer
  /// turn it on.
  bool centre_on_bore_rim = false;
  /// ... and opened no wider than the rim's diameter less twice this (m): the rim's points lie
  /// a fraction of a sample outside its edge, and the blades stop at the wall.
  double bore_rim_clearance = 0.0002;
  /// ... sought within this of the fit's axis (m; RimCentreOptions::search). grippers/bore
  /// looks 5 mm out: its 5 mm-radius blades fit an 18 mm bore at a chord as well as at its
  /// diameter, and within 2.5 mm no rim was found for 101 of 200 runs on a bearing ring.
  double bore_rim_search = 0.0025;
  /// Slid family members: a fit that was a new grasp and leaves a translation free (a shaft
  /// slides along a groove, flat pads over two parallel walls) is also moved along each free
  /// direction by ±step, ±2·step, ... up to max_slide (m; step 0 = none), and each copy that
  /// still holds is checked as a grasp of its own. The step should exceed dedup_distance.
  double free_translation_slide_step = 0.006;
  double free_translation_max_slide = 0.018;
  /// A slid member is kept only if its coverage is at least this fraction of the fit's: slid
  /// off a part's end the fingers keep a strip of contact that scores well and holds poorly.
  double free_translation_min_coverage = 0.7;
  /// ... and only if its point-to-plane RMS is at most this factor of the fit's: a groove slid
  /// from a bolt's shank onto its thicker neck or a shaft's step sinks into it.
  double free_translation_max_rms_growth = 1.2;
  /// ... or at most this, metres, whichever is larger: on a noise-free surface (a CAD-clean
  /// cloud, completed sides) a fit's RMS is about 0 and growth x RMS drops nearly every slid
  /// copy (a 4 mm wall with completed sides: 1 of 4 grasps slid, 4 of 6 with 0.2 mm). The same
  /// 40 single-part scenes gave the same grasps with 0, 0.1 and 0.2 mm (docs/planner.md).
  double free_translation_min_rms_bound = 0.0002;
  /// Free directions within this angle of the fit's approach are not slid along (rad): deeper
  /// or shallower blades in a bore stand on the seeds that would find the bore's other grasps.
  double free_translation_approach_angle = 0.5235987755982988;  ///< 30°.
  /// Slid members that pass the checks are tilted too, as the fit they were slid from is (the
  /// same free rotation moved with them): a pad or groove fit slid along a wall or a shaft is
  /// tilted at each place it was slid to, not only at its first. On the 40 single parts with their
  /// grippers (scene seed 11, plan seeds 1-3) 27 / 24 / 22 -> 28 / 27 / 26 parts with >= 10
  /// grasps, 93.1 / 91.6 / 92.8 % -> 93.1 / 91.3 / 92.4 % passing (docs/planner.md).
  bool tilt_slid_members = true;
  FreeTranslationOptions free_translation = {};
  /// The contact allowance of the collision test grows to this many times the fit's
  /// point-to-plane RMS on noisy clouds (never below the gripper's own allowance): at 3x a
  /// 20 mm shaft on a stereo cloud (σ ≈ 0.6 mm) lost 85 of 200 fits to its own noisy points.
  double noise_allowance_factor = 5.0;
  /// Diminishing returns per region: each grasp a region (k-means cluster) has already given
  /// adds this to the regret of its later accepted grasps, so sampling spreads over parts.
  double region_saturation = 0.1;
  /// Approach along the support: with a bin model the bin's downward direction (−z_B in C),
  /// else, when scene preparation found a support plane (a table), into that plane; only
  /// without either explorer.pose.approach_axis_C. Cameras are rarely mounted looking straight
  /// down: on simulated bins (camera 11° off vertical) tilted grasps put the opened downhill
  /// finger into the floor.
  bool approach_from_support = true;
  /// Past the paper: the finger bodies are also tested against the hidden lower half of a round
  /// (or symmetric) part, mirrored from its visible top about the axis of a circle fitted between
  /// the fingers (CheckHiddenHalf; reason `collision:hidden:<finger>`). Off by default: it
  /// helps a collared pipe coupling and costs stepped shafts (HiddenHalfOptions::enabled).
  HiddenHalfOptions hidden_half = {};
  BaselineExplorerOptions explorer = {};
  IsfOptions isf = {};
  CollisionCheckOptions collision = {};
  ScenePreparationOptions scene = {};
};

/// kInvalidArgument naming the bad field.
absl::Status Validate(const PlannerOptions& options);

/// One planning request. The cloud is in frame C (usually the camera), metres.
struct PlanRequest {
  PointCloud cloud;
  std::optional<AlignedBox> roi_C = std::nullopt;  ///< Seeds and grasp points must lie inside.
  std::optional<BinModel> bin = std::nullopt;      ///< Bin walls/floor as obstacles.
  uint64_t seed = 1;                               ///< Every random choice derives from it.
  PlannerOptions options = {};
  /// Record every ISF run's start, fit and verdict in PlanResult::seed_outcomes (for
  /// diagnosis: `fitgrasp plan --trace`).
  bool record_seeds = false;
};

/// What became of one ISF run (PlanRequest::record_seeds).
struct SeedOutcome {
  Seed seed;            ///< Where ISF started.
  std::string verdict;  ///< "accepted", "duplicate" or the rejection reason (isf:*, ...).
  /// ISF's own account of a run that lost the surface or hit a limit, e.g. "level 3 iteration
  /// 1: too_few_correspondences (0 + 2 pairs)": which pyramid level and iteration, and the pairs
  /// left per finger. Empty for runs that converged normally.
  std::string detail;
  bool fitted = false;      ///< ISF converged: `fit` holds its (checked) pose and terms.
  GraspCandidate fit;       ///< Valid when `fitted`.
  int family_accepted = 0;  ///< Tilted, spun or slid members of this fit accepted as grasps.
};

/// Cooperative stop signals, checked between ISF runs.
struct PlanControl {
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  /// Hard stop (e.g. the RPC deadline); the earlier of this and start + time_budget_s applies.
  std::optional<std::chrono::steady_clock::time_point> deadline = std::nullopt;
  const std::atomic<bool>* cancel = nullptr;  ///< Not owned; may be null.
};

/// What a plan did and why it stopped.
struct PlanResult {
  std::vector<GraspCandidate> grasps;  ///< Best first (rank 0 = best).
  /// "max_grasps", "isf_budget", "time_budget", "deadline", "cancelled", "explorer_exhausted" or
  /// "empty_bin" (a bin model and nothing above its floor: no ISF run, `no_grasp_reason` says so).
  std::string stop_reason;
  std::string explorer;
  int isf_runs = 0;
  /// The plan was short of max_grasps after max_isf_runs and went on to short_list_isf_runs.
  bool short_list_runs = false;
  std::map<std::string, int>
      rejections;  ///< Reason -> count (isf:*, width_limit, collision:*, ...).
  int duplicates = 0;
  int skipped_seeds = 0;  ///< Seeds not run: they started on an accepted grasp.
  /// Accepted grasps that are tilted, spun or slid members of a family (counted in `grasps`).
  int tilted_grasps = 0;
  int input_points = 0;
  int scene_points = 0;
  double prepare_ms = 0.0;
  ScenePreparationTimes prepare_times;  ///< Where prepare_ms went.
  double first_grasp_ms = -1.0;         ///< -1 when none was found.
  double total_ms = 0.0;
  /// Set when no grasp was found: the most common rejection, in words.
  std::string no_grasp_reason;
  std::vector<SeedOutcome> seed_outcomes;  ///< In run order; only with record_seeds.
};

/// Receives each accepted grasp (rank not yet known) as soon as its batch has been checked, in
/// seed order, on the thread that called Plan.
using GraspCallback = std::function<void(const GraspCandidate&)>;

/// Baseline-ISF (and later RCNN-ISF) planning: explorer seeds → ISF per seed on the pool →
/// checks (width, fit, reach, collision) → de-duplication → best-first list. Thread-safe: one
/// planner may serve concurrent requests (it keeps no per-request state).
class GraspPlanner {
 public:
  /// `pool` runs the ISF work (not owned, may be null: everything runs on the caller's thread).
  explicit GraspPlanner(ThreadPool* pool = nullptr) : pool_(pool) {}

  /// Plans on `request` with `gripper` (and its collision volume, built once per gripper).
  /// `explorer` may be null (the baseline explorer is used). A plan with no grasp is a result
  /// (empty list with no_grasp_reason), not an error. Errors: kInvalidArgument for bad input or
  /// options, kCancelled when cancelled before the scene was ready.
  absl::StatusOr<PlanResult> Plan(const GripperModel& gripper,
                                  const GripperCollisionVolume& collision,
                                  const PlanRequest& request, const GraspCallback& on_grasp = {},
                                  const PlanControl& control = {},
                                  Explorer* explorer = nullptr) const;

  /// The pool the ISF work runs on (may be null).
  ThreadPool* pool() const { return pool_; }

 private:
  ThreadPool* pool_;
};

}  // namespace fitgrasp
