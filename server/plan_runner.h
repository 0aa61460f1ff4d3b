#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "absl/status/statusor.h"

#include "core/common/thread_pool.h"
#include "core/planning/grasp_planner.h"
#include "fitgrasp/v1/grasp_planner_service.pb.h"
#include "proto/convert/service_types.h"
#include "server/model_registry.h"
#include "server/server_config.h"
#include "server/service_metrics.h"

namespace fitgrasp::server {

/// A plan request checked and resolved against the server's models and limits, ready to run.
/// The cloud stays in the request message until Run decodes it.
struct PreparedPlan {
  std::string request_id = {};
  std::shared_ptr<const LoadedGripper> gripper = {};
  ServicePlanRequest request = {};  ///< Everything but the cloud's points.
  PlannerOptions options = {};      ///< Server defaults + the request's overrides, validated.
  uint64_t seed = 1;
  std::chrono::steady_clock::time_point arrival =
      {};  ///< found_after_s and the budget count from it.
  std::optional<std::chrono::steady_clock::time_point> deadline;  ///< The RPC deadline, if any.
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
  /// (kFailedPrecondition for "rcnn" without a detector), option validation.
  absl::StatusOr<PreparedPlan> Prepare(
      const v1::PlanRequest& request, std::string request_id,
      std::chrono::steady_clock::time_point arrival,
      std::optional<std::chrono::steady_clock::time_point> deadline) const;

  /// Receives each accepted grasp with its found-order index, on the thread that calls Run.
  using GraspSink = std::function<void(const GraspCandidate& grasp, int index)>;

  /// Decodes the cloud and plans (for a plan thread); stops between ISF batches once `cancel`
  /// is set or the deadline passes. Errors: kInvalidArgument (cloud content, e.g. NaN),
  /// kCancelled (cancelled while the scene was being prepared), kDeadlineExceeded (the
  /// planner stopped at the call's deadline).
  absl::StatusOr<PlanReply> Run(const PreparedPlan& plan, const v1::PlanRequest& request,
                                const std::atomic<bool>& cancel, const GraspSink& on_grasp) const;

 private:
  const ModelRegistry* models_;
  ServiceMetrics* metrics_;
  GraspPlanner planner_;
  PlannerDefaults defaults_;
  LimitOptions limits_;
};

}  // namespace fitgrasp::server
