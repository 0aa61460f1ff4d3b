#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"

#include "core/common/thread_pool.h"
#include "core/planning/grasp_planner.h"
#include "fitgrasp/v1/grasp_planner_service.pb.h"
#include "proto/convert/service_types.h"
#include "server/model_registry.h"
#include "server/server_config.h"
#include "server/service_metrics.h"

namespace fitgrasp::server {

/// One gripper of a prepared plan and the options to plan with it.
struct PreparedTool {
  std::shared_ptr<const LoadedGripper> gripper = {};
  /// Server defaults, then the gripper's YAML planner defaults, then the request's overrides;
  /// within the server's limits and validated.
  PlannerOptions options = {};
};

/// A plan request checked and resolved against the server's models and limits, ready to run.
/// The cloud stays in the request message until Run decodes it.
struct PreparedPlan {
  std::string request_id = {};
  /// The request's gripper, or its tool set's grippers in the request's order (never empty).
  std::vector<PreparedTool> tools = {};
  ServicePlanRequest request = {};  ///< Everything but the cloud's points.
  uint64_t seed = 1;
  std::chrono::steady_clock::time_point arrival =
      {};  ///< found_after_s and the budget count from it.
  std::optional<std::chrono::steady_clock::time_point> deadline;  ///< The RPC deadline, if any.
  /// The request named a tool set (planned with PlanWithToolSet).
  bool tool_set() const { return !request.tool_set.empty(); }
};

/// What the server does for one plan call, apart from gRPC: checks, the planner call, metrics
/// and the log line. Thread-safe (holds no per-request state).
class PlanRunner {
 public:
  /// None of the pointers is owned; all must outlive the runner.
  PlanRunner(const ModelRegistry* models, ThreadPool* isf_pool, ServiceMetrics* metrics,
             PlannerDefaults defaults, LimitOptions limits);

  /// Constant-time checks and resolution, for the RPC thread: cloud shape and size limit, ROI,
  /// bin, limits of max_grasps and the overrides, gripper (kNotFound), explorer
  /// (kFailedPrecondition for "rcnn" without a detector), option validation. A tool set is
  /// checked first (kInvalidArgument: `gripper` set too, more than max_tool_set names, an empty
  /// or repeated name), then each of its grippers as one gripper is, the error naming it.
  absl::StatusOr<PreparedPlan> Prepare(
      const v1::PlanRequest& request, std::string request_id,
      std::chrono::steady_clock::time_point arrival,
      std::optional<std::chrono::steady_clock::time_point> deadline) const;

  /// Receives each accepted grasp with its found-order index and its gripper's name, on the
  /// thread that calls Run.
  using GraspSink =
      std::function<void(const GraspCandidate& grasp, int index, const std::string& gripper)>;

  /// Decodes the cloud and plans (for a plan thread): with the one gripper, or with the tool set
  /// (PlanWithToolSet: its grasps ranked in one list, GraspCandidate::tool its position in the
  /// set); stops between ISF batches once `cancel` is set or the deadline passes. Errors:
  /// kInvalidArgument (cloud content, e.g. NaN), kCancelled (cancelled while the scene was being
  /// prepared), kDeadlineExceeded (the planner stopped at the call's deadline).
  absl::StatusOr<PlanReply> Run(const PreparedPlan& plan, const v1::PlanRequest& request,
                                const std::atomic<bool>& cancel, const GraspSink& on_grasp) const;

 private:
  // The gripper `name` and its options for `request` (Prepare's per-gripper checks).
  absl::StatusOr<PreparedTool> PrepareTool(const std::string& name,
                                           const ServicePlanRequest& request) const;

  const ModelRegistry* models_;
  ServiceMetrics* metrics_;
  GraspPlanner planner_;
  PlannerDefaults defaults_;
  LimitOptions limits_;
};

}  // namespace fitgrasp::server
