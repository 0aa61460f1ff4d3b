#include "proto/convert/service_types.h"

#include <algorithm>

#include "absl/strings/str_join.h"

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

PlanReply ToolSetReply(const ToolSetPlanResult& set, const std::vector<std::string>& grippers) {
  PlanReply reply{.gripper = absl::StrJoin(grippers, ","), .tools = grippers};
  PlanResult& r = reply.result;
  r.grasps = set.grasps;
  r.stop_reason = set.stop_reason;
  r.isf_runs = set.isf_runs;
  r.short_list_runs = set.short_list_round;
  r.first_grasp_ms = set.first_grasp_ms;
  r.total_ms = set.total_ms;
  r.no_grasp_reason = set.no_grasp_reason;
  r.prepare_ms = set.shared_prepare_ms;
  for (size_t t = 0; t < set.per_tool.size(); ++t) {
    const PlanResult& p = set.per_tool[t];
    r.explorer = p.explorer;
    for (const auto& [reason, n] : p.rejections) r.rejections[reason] += n;
    r.duplicates += p.duplicates;
    r.skipped_seeds += p.skipped_seeds;
    r.input_points = p.input_points;
    r.scene_points = std::max(r.scene_points, p.scene_points);
    r.prepare_ms += p.prepare_ms;
    reply.per_gripper.push_back({.gripper = t < grippers.size() ? grippers[t] : std::string(),
                                 .grasps = static_cast<int>(p.grasps.size()),
                                 .isf_runs = p.isf_runs,
                                 .stop_reason = p.stop_reason,
                                 .plan_s = p.total_ms * 1e-3});
  }
  for (const GraspCandidate& g : r.grasps) {
    if (g.family_tilt != 0.0 || g.family_slide != 0.0) ++r.tilted_grasps;
  }
  return reply;
}

}  // namespace fitgrasp
