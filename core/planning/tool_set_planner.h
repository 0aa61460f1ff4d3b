#pragma once

#include <string>
#include <vector>

#include "absl/status/statusor.h"

#include "core/gripper/gripper_model.h"
#include "core/planning/grasp_candidate.h"
#include "core/planning/grasp_collision_checker.h"
#include "core/planning/grasp_planner.h"

namespace fitgrasp {

/// One gripper of a tool set (a cell with a tool changer, or several arms): the model, its
/// collision volume and the planner options to plan with it (usually its YAML's `planner:`
/// defaults with the caller's overrides on top). Pointers are not owned and must outlive the
/// call.
struct Tool {
  const GripperModel* gripper = nullptr;
  const GripperCollisionVolume* collision = nullptr;
  PlannerOptions options;
};

/// What a tool-set plan found: the grasps of all tools in one best-first list, and each tool's
/// own plan.
struct ToolSetPlanResult {
  /// At most `max_grasps` grasps, best first over all tools (GraspCandidate::tool says whose,
  /// rank is the position here). Ranked as one plan ranks its own: grasps with a clear approach
  /// first, then by score (the fit's point-to-plane RMS, comparable across fingertips); ties keep
  /// the tools' order.
  std::vector<GraspCandidate> grasps;
  /// Each tool's plan, one per tool in the order of the tools (its grasps with their own ranks
  /// and tool). A tool the call never reached, because the caller's deadline passed or it was
  /// cancelled while an earlier tool planned, has stop_reason "not_run", no ISF run, and a
  /// no_grasp_reason saying so.
  std::vector<PlanResult> per_tool;
  /// "max_grasps" when `grasps` is full; else "cancelled" or "deadline" when a tool's plan was
  /// cut short by the caller's control; else "empty_bin" when every tool's was; else
  /// "tools_exhausted" (every tool planned to its own stop).
  std::string stop_reason;
  int isf_runs = 0;  ///< Over all tools and rounds.
  /// The first round's merged list was short of max_grasps, and tools planned again to their
  /// short_list_isf_runs (their per_tool entries are the second round's plans).
  bool short_list_round = false;
  double first_grasp_ms = -1.0;  ///< Since the call; -1 when no tool found one.
  /// Thinning the cloud and estimating its normals once for every tool, ms (0 when each tool
  /// prepared its own: the cloud had normals, or the tools thin or estimate differently).
  double shared_prepare_ms = 0.0;
  double total_ms = 0.0;        ///< Wall time of the call (the tools plan one after another).
  std::string no_grasp_reason;  ///< When no tool found a grasp: each tool's reason, named.
};

/// Past the paper: plans `request` with every tool in turn (each with its own options; the
/// request's own options give only `max_grasps` of the merged list) and merges their grasps into
/// one ranked list, so a cell whose parts rest in poses no single fingertip holds can pick each
/// with the gripper that fits it. `on_grasp` receives each accepted grasp as it is found, with
/// `tool` set; each tool's grasps carry `found_after_s` from the start of this call. Each tool
/// gets its own time budget (its options' time_budget_s); `control`'s deadline and cancel flag
/// bound the whole call. Deterministic for a given seed, like one plan. A cloud without normals
/// (a real sensor's) is thinned and given normals once, as each plan would (PlanningScene::Build),
/// when every tool thins on the same voxel and estimates normals the same way (the shipped
/// grippers do): six plans of the 147k-point PCL stereo mug scan spent 9.9 s preparing it.
/// Errors: kInvalidArgument for no tool, a null gripper or volume, or a tool's bad options (its
/// gripper named); otherwise those of GraspPlanner::Plan, prefixed with the tool's gripper name.
absl::StatusOr<ToolSetPlanResult> PlanWithToolSet(const GraspPlanner& planner,
                                                  const std::vector<Tool>& tools,
                                                  const PlanRequest& request,
                                                  const GraspCallback& on_grasp = {},
                                                  const PlanControl& control = {});

}  // namespace fitgrasp
