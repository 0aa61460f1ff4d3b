#include "core/planning/planner_overrides.h"

#include <cmath>
#include <functional>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"

namespace fitgrasp {
namespace {

struct Entry {
  PlannerOverrideInfo info;
  std::function<absl::Status(double, PlannerOptions*)> apply;
};

absl::Status Whole(const std::string& name, double v, int lo, int hi, int* out) {
  if (v != std::floor(v) || v < lo || v > hi) {
    return absl::InvalidArgumentError(absl::StrCat(
        "planner option ", name, " must be a whole number in [", lo, ", ", hi, "], got ", v));
  }
  *out = static_cast<int>(v);
  return absl::OkStatus();
}

absl::Status Real(const std::string& name, double v, double lo, double hi, double* out) {
  if (!std::isfinite(v) || v < lo || v > hi) {
    return absl::InvalidArgumentError(
        absl::StrCat("planner option ", name, " must be in [", lo, ", ", hi, "], got ", v));
  }
  *out = v;
  return absl::OkStatus();
}

absl::Status Flag(const std::string& name, double v, bool* out) {
  if (v != 0.0 && v != 1.0) {
    return absl::InvalidArgumentError(
        absl::StrCat("planner option ", name, " must be 0 or 1, got ", v));
  }
  *out = v == 1.0;
  return absl::OkStatus();
}

#define FITGRASP_INT(key, field, lo, hi, text)                                                \
  {                                                                                           \
    {key, text}, [](double v, PlannerOptions* o) { return Whole(key, v, lo, hi, &o->field); } \
  }
#define FITGRASP_REAL(key, field, lo, hi, text)                                              \
  {                                                                                          \
    {key, text}, [](double v, PlannerOptions* o) { return Real(key, v, lo, hi, &o->field); } \
  }
#define FITGRASP_FLAG(key, field, text)                                              \
  {                                                                                  \
    {key, text}, [](double v, PlannerOptions* o) { return Flag(key, v, &o->field); } \
  }

const std::vector<Entry>& Entries() {
  static const std::vector<Entry>* entries = new std::vector<Entry>{
      FITGRASP_INT("max_grasps", max_grasps, 1, 10000, "stop after this many distinct grasps"),
      FITGRASP_INT("max_isf_runs", max_isf_runs, 1, 1000000, "seed budget"),
      FITGRASP_INT("short_list_isf_runs", short_list_isf_runs, 0, 1000000,
                   "a plan short of max_grasps goes on to this many ISF runs"),
      FITGRASP_INT("batch_size", batch_size, 1, 256, "seeds per guided-sampling round"),
      FITGRASP_REAL("time_budget_s", time_budget_s, 1e-3, 3600.0, "planning time budget, s"),
      FITGRASP_REAL("min_finger_coverage", min_finger_coverage, 0.0, 1.0,
                    "fraction of each finger's contact samples that must touch"),
      FITGRASP_REAL("max_point_to_plane_rms", max_point_to_plane_rms, 1e-6, 0.05,
                    "largest accepted fit residual, m"),
      FITGRASP_REAL(
          "max_squeeze_angle", max_squeeze_angle, 0.0, 3.1416,
          "largest angle between the squeeze and a finger's surface normal, rad (0 = off)"),
      FITGRASP_REAL("reach_cone_half_angle", reach_cone_half_angle, 0.0, 3.1416,
                    "largest approach angle from the approach axis, rad"),
      FITGRASP_REAL("dedup_distance", dedup_distance, 0.0, 1.0, "same-grasp distance, m"),
      FITGRASP_REAL("skip_seeds_near_grasps", skip_seeds_near_grasps, 0.0, 0.1,
                    "skip seeds starting this close to an accepted grasp, m (0 = off)"),
      FITGRASP_REAL("dedup_angle", dedup_angle, 0.0, 3.1416, "same-grasp angle, rad"),
      FITGRASP_REAL("noise_allowance_factor", noise_allowance_factor, 0.0, 20.0,
                    "contact allowance as a multiple of the fit's RMS"),
      FITGRASP_REAL("region_saturation", region_saturation, 0.0, 1.0,
                    "regret added per grasp a region has already given"),
      FITGRASP_REAL("floor_clearance", floor_clearance, 0.0, 0.05,
                    "fingertip clearance above the support plane, m"),
      FITGRASP_REAL("floor_clearance_sigmas", floor_clearance_sigmas, 0.0, 10.0,
                    "fingertip clearance as a multiple of the floor's depth noise"),
      FITGRASP_REAL("max_floor_lift", max_floor_lift, 0.0, 0.05,
                    "largest back-off along the approach to clear the floor, m (0 = off)"),
      FITGRASP_REAL("free_rotation_max_ratio", free_rotation.max_ratio, 0.0, 1.0,
                    "stiffness ratio below which a rotation counts as free"),
      FITGRASP_REAL("free_rotation_error_growth", free_rotation.max_error_growth, 1.0, 100.0,
                    "largest fit-error growth accepted when turning a free rotation"),
      FITGRASP_REAL("free_rotation_tilt_step", free_rotation_tilt_step, 0.0, 3.1416,
                    "tilt between free-rotation family members, rad (0 = aligned member only)"),
      FITGRASP_REAL("free_rotation_max_tilt", free_rotation_max_tilt, 0.0, 3.1416,
                    "largest tilt of a free-rotation family member, rad"),
      FITGRASP_REAL("free_rotation_spin_step", free_rotation_spin_step, 0.0, 3.1416,
                    "spin between members of a free rotation about the approach, rad (0 = off)"),
      FITGRASP_REAL("collision_tilt_step", collision_tilt_step, 0.0, 1.5708,
                    "turn between flat-pad members of a colliding fit about its jaw axis, rad "
                    "(0 = off)"),
      FITGRASP_REAL("collision_tilt_max", collision_tilt_max, 0.0, 1.5708,
                    "largest turn of a colliding flat-pad fit about its jaw axis, rad"),
      FITGRASP_REAL("free_rotation_spin_axis_angle", free_rotation_spin_axis_angle, 0.0, 1.5708,
                    "free axis within this of the approach counts as a spin, rad"),
      FITGRASP_REAL("free_translation_slide_step", free_translation_slide_step, 0.0, 0.1,
                    "slide between members along a fit's free translation, m (0 = off)"),
      FITGRASP_REAL("free_translation_max_slide", free_translation_max_slide, 0.0, 0.2,
                    "largest slide of a free-translation family member, m"),
      FITGRASP_REAL("free_translation_min_coverage", free_translation_min_coverage, 0.0, 1.0,
                    "coverage a slid member keeps, as a fraction of the fit's"),
      FITGRASP_REAL("free_translation_approach_angle", free_translation_approach_angle, 0.0, 1.5708,
                    "free directions this close to the approach are not slid, rad"),
      FITGRASP_REAL("free_translation_max_rms_growth", free_translation_max_rms_growth, 1.0, 100.0,
                    "largest residual growth of a slid member, as a factor of the fit's"),
      FITGRASP_REAL("free_translation_min_rms_bound", free_translation_min_rms_bound, 0.0, 0.01,
                    "residual a slid member may always reach, m (the growth bound's floor)"),
      FITGRASP_FLAG("tilt_slid_members", tilt_slid_members,
                    "tilt slid family members as their fit is tilted (0/1)"),
      FITGRASP_REAL("free_translation_max_ratio", free_translation.max_ratio, 0.0, 1.0,
                    "stiffness ratio below which a translation counts as free"),
      FITGRASP_FLAG("align_to_shaft_axis", align_to_shaft_axis,
                    "turn a groove's fit onto the shaft axis the scene shows (0/1)"),
      FITGRASP_REAL("shaft_axis_min_turn", shaft_axis_min_turn, 0.0, 0.17,
                    "smallest turn onto the shaft axis that is made, rad"),
      FITGRASP_FLAG("centre_on_bore_rim", centre_on_bore_rim,
                    "move an internal grip onto the centre of its bore's rim (0/1)"),
      FITGRASP_REAL("bore_rim_clearance", bore_rim_clearance, 0.0, 0.005,
                    "a rim-centred grip opens to the rim's diameter less twice this, m"),
      FITGRASP_REAL("bore_rim_search", bore_rim_search, 0.0005, 0.01,
                    "a bore's rim is sought within this of the fitted blades' axis, m"),
      FITGRASP_FLAG("spin_about_bore_centre", spin_about_bore_centre,
                    "spin an internal grip about its bore's fitted axis (0/1)"),
      FITGRASP_FLAG("free_rotation_polish_tilted", free_rotation.polish_tilted,
                    "polish tilted family members with level-0 ISF (0/1)"),
      FITGRASP_FLAG("seat_fingers", seat_fingers,
                    "move each finger out to where it touches the surface after fitting (0/1)"),
      FITGRASP_FLAG("seat_on_round_section", seat_on_round_section,
                    "seat an external grip centred on the round section between its fingers (0/1)"),
      FITGRASP_REAL("round_seating_clearance", round_seating.clearance, 0.0, 0.002,
                    "each face of a grip seated on a round section stops this far off it, m"),
      FITGRASP_REAL("round_seating_max_rms", round_seating.section.max_rms, 0.0001, 0.01,
                    "largest radial RMS of the section a grip is seated on, m"),
      FITGRASP_FLAG("hidden_half", hidden_half.enabled,
                    "test the fingers against a round part's mirrored hidden half (0/1)"),
      FITGRASP_REAL("hidden_half_max_rms", hidden_half.max_rms, 0.0001, 0.01,
                    "largest radial RMS of the section the hidden half is mirrored from, m"),
      FITGRASP_REAL("hidden_half_allowance", hidden_half.contact_allowance, 0.0, 0.005,
                    "mirrored hidden-half points this close to a contact face are contact, m"),
      FITGRASP_FLAG("align_pads", align_pads,
                    "turn flat pads parallel to the faces under them after fitting (0/1)"),
      FITGRASP_REAL("align_pads_max_turn", pad_alignment.max_turn, 0.0, 1.5708,
                    "largest turn of a pad fit onto its faces, rad"),
      FITGRASP_FLAG("approach_from_support", approach_from_support,
                    "approach along the bin's down axis or into the table plane (0/1)"),
      FITGRASP_FLAG("align_free_rotation", align_free_rotation,
                    "turn free rotations toward the approach axis (0/1)"),
      FITGRASP_INT("clusters", explorer.clusters, 1, 1000, "k-means centres (K)"),
      FITGRASP_FLAG("sample_members", explorer.sample_members,
                    "later seeds of a centre start anywhere in its cluster (0/1)"),
      FITGRASP_REAL("exploration", explorer.exploration, 0.0, 100.0, "UCB exploration weight"),
      FITGRASP_REAL("seed_depth", explorer.pose.depth, -0.1, 0.1,
                    "seed origin beyond the anchor along the approach, m"),
      FITGRASP_REAL("seed_cone_half_angle", explorer.pose.cone_half_angle, 0.0, 3.1416,
                    "seed approach cone, rad"),
      FITGRASP_REAL(
          "seed_floor_clearance", explorer.pose.floor_clearance, 0.0, 0.05,
          "seeds beside a low part start with the fingertips this far above the floor, m"),
      FITGRASP_INT("seed_centre_steps", explorer.pose.centre_steps, 0, 20,
                   "lateral mean-shift steps of a seed toward its neighbourhood's centroid"),
      FITGRASP_INT("isf_levels", isf.levels, 1, 8, "ISF pyramid levels (L)"),
      FITGRASP_INT("isf_max_iterations", isf.max_iterations, 1, 100000, "ISF I0"),
      FITGRASP_REAL("isf_tolerance", isf.tolerance, 1e-6, 0.5, "ISF epsilon0"),
      FITGRASP_REAL("approach_distance", collision.approach_distance, 0.0, 2.0,
                    "straight approach checked free, m"),
      FITGRASP_REAL("pregrasp_clearance", collision.pregrasp_clearance, 0.0, 0.1,
                    "jaw release per side from the fitted width for the approach, m"),
      FITGRASP_REAL("approach_margin", collision.approach_margin, 0.0, 0.01,
                    "grasps whose approach is not clear by this much across it rank last, m"),
      FITGRASP_INT("collision_min_points", collision.min_points, 1, 1000,
                   "obstacle points needed inside a part to call it a collision"),
      FITGRASP_REAL("bin_wall_clearance", scene.bin_collision.wall_clearance, 0.0, 0.02,
                    "gap kept to the bin's walls and rims, tested as solids, m"),
      FITGRASP_REAL("scene_voxel", scene.voxel, 0.0, 0.05, "voxel the cloud is thinned on, m"),
      FITGRASP_FLAG("fit_bin_contents_only", scene.fit_bin_contents_only,
                    "with a bin model, fit only the bin's contents (0/1)"),
      FITGRASP_REAL("isf_floor_band", scene.isf_floor_band, 0.0, 0.005,
                    "points this close to the floor are not fitted (widened to 3 sigma), m"),
      FITGRASP_FLAG("side_completion", scene.side_completion.enabled,
                    "virtual walls below sharp part edges (0/1)"),
      FITGRASP_REAL("side_completion_max_depth", scene.side_completion.max_depth, 0.0, 0.2,
                    "deepest a virtual wall reaches below its edge, m (0 = to the lower level)"),
      FITGRASP_REAL("side_completion_min_step", scene.side_completion.min_step, 0.0005, 0.05,
                    "smallest height drop below an edge that gets a virtual wall, m"),
      FITGRASP_REAL("side_completion_spacing", scene.side_completion.spacing, 0.0002, 0.01,
                    "spacing of the virtual points down a wall, m"),
      FITGRASP_REAL("side_completion_edge_offset", scene.side_completion.edge_offset, 0.0, 0.005,
                    "virtual walls stand this far out of the last point seen on their face, m"),
      FITGRASP_REAL("side_completion_long_edge_radius", scene.side_completion.long_edge_fit_radius,
                    0.001, 0.05, "walls along a straight edge take its line within this radius, m"),
      FITGRASP_REAL("side_completion_longest_edge_radius",
                    scene.side_completion.longest_edge_fit_radius, 0.0, 0.1,
                    "walls along a long straight edge try its line within this radius first, m"),
      FITGRASP_REAL("side_completion_max_line_rms", scene.side_completion.max_line_rms, 0.0001,
                    0.005, "an edge is straight when its points lie on a line within this RMS, m"),
      FITGRASP_INT("side_completion_look_ahead", scene.side_completion.look_ahead_cells, 1, 20,
                   "cells beyond an edge whose highest level a virtual wall goes down to"),
      FITGRASP_REAL("side_completion_end_tilt", scene.side_completion.max_end_edge_tilt, 0.0,
                    1.5707963267948966,
                    "tilted faces up to this from up get walls at their ends, rad"),
      FITGRASP_REAL("side_completion_max_lean", scene.side_completion.max_wall_lean, 0.0,
                    1.0471975511965976,
                    "walls lean with their face's tilt up to this, rad (0 = off)"),
      FITGRASP_REAL("side_completion_min_lean", scene.side_completion.min_wall_lean, 0.0,
                    1.0471975511965976, "walls lean only when their face is tilted this much, rad"),
      FITGRASP_REAL("flat_part_min_height", scene.flat_parts.min_height, 0.0, 0.005,
                    "find parts lying flat this high and up, below the floor margin, m (0 = off)"),
  };
  return *entries;
}

}  // namespace

const std::vector<PlannerOverrideInfo>& ListPlannerOverrides() {
  static const std::vector<PlannerOverrideInfo>* list = [] {
    auto* out = new std::vector<PlannerOverrideInfo>();
    for (const Entry& e : Entries()) out->push_back(e.info);
    return out;
  }();
  return *list;
}

absl::Status ApplyPlannerOverride(const std::string& name, double value, PlannerOptions* options) {
  for (const Entry& e : Entries()) {
    if (e.info.name == name) return e.apply(value, options);
  }
  std::vector<std::string> names;
  for (const Entry& e : Entries()) names.push_back(e.info.name);
  return absl::InvalidArgumentError(absl::StrCat("unknown planner option '", name,
                                                 "' (known: ", absl::StrJoin(names, ", "), ")"));
}

absl::Status ApplyGripperPlannerDefaults(const GripperSpec& gripper, PlannerOptions* options) {
  for (const GripperSpec::PlannerDefault& d : gripper.planner_defaults) {
    if (absl::Status s = ApplyPlannerOverride(d.name, d.value, options); !s.ok()) {
      return absl::InvalidArgumentError(absl::StrCat(
          d.where, ": gripper '", gripper.name, "', field 'planner.", d.name, "': ", s.message()));
    }
  }
  return absl::OkStatus();
}

absl::Status ApplyPlannerOverride(const std::string& assignment, PlannerOptions* options) {
  const size_t eq = assignment.find('=');
  double value = 0.0;
  if (eq == std::string::npos || !absl::SimpleAtod(assignment.substr(eq + 1), &value)) {
    return absl::InvalidArgumentError(
        absl::StrCat("planner option must be name=number, got '", assignment, "'"));
  }
  return ApplyPlannerOverride(assignment.substr(0, eq), value, options);
}

}  // namespace fitgrasp
