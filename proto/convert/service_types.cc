#include "proto/convert/service_types.h"

namespace fitgrasp {

std::string_view ExplorerChoiceName(ExplorerChoice choice) {
  switch (choice) {
    case ExplorerChoice::kServerDefault:
      return "default";
    case ExplorerChoice::kBaseline:
      return "baseline";
    case ExplorerChoice::kRcnn:
      return "rcnn";
    case ExplorerChoice::kAuto:
      return "auto";
  }
  return "default";
}

std::optional<ExplorerChoice> ParseExplorerChoice(std::string_view name) {
  for (const ExplorerChoice c : {ExplorerChoice::kServerDefault, ExplorerChoice::kBaseline,
                                 ExplorerChoice::kRcnn, ExplorerChoice::kAuto}) {
    if (name == ExplorerChoiceName(c)) return c;
  }
  return std::nullopt;
}

absl::StatusOr<PlannerOptions> ApplyOverrides(PlannerOptions base, const PlannerOverrides& o,
                                              std::optional<int> max_grasps) {
  if (max_grasps) base.max_grasps = *max_grasps;
  if (o.max_isf_runs) base.max_isf_runs = *o.max_isf_runs;
  if (o.time_budget_s) base.time_budget_s = *o.time_budget_s;
  if (o.min_finger_coverage) base.min_finger_coverage = *o.min_finger_coverage;
  if (o.max_point_to_plane_rms) base.max_point_to_plane_rms = *o.max_point_to_plane_rms;
  if (o.reach_cone_half_angle) base.reach_cone_half_angle = *o.reach_cone_half_angle;
  if (o.workspace_C) base.workspace_C = *o.workspace_C;
  if (o.dedup_distance) base.dedup_distance = *o.dedup_distance;
  if (o.dedup_angle) base.dedup_angle = *o.dedup_angle;
  if (o.voxel) base.scene.voxel = *o.voxel;
  if (o.approach_axis_C) base.explorer.pose.approach_axis_C = *o.approach_axis_C;
  if (o.approach_distance) base.collision.approach_distance = *o.approach_distance;
  if (o.batch_size) base.batch_size = *o.batch_size;
  for (const auto& [name, value] : o.by_name) {
    if (absl::Status s = ApplyPlannerOverride(name, value, &base); !s.ok()) return s;
  }
  return base;
}

}  // namespace fitgrasp
