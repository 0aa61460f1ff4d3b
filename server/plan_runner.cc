#include "server/plan_runner.h"

#include <spdlog/spdlog.h>

#include <vector>

#include "absl/strings/str_cat.h"

#include "core/common/status_macros.h"
#include "core/planning/planner_overrides.h"
#include "proto/convert/convert.h"

namespace fitgrasp::server {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

absl::Status Within(int value, int limit, const char* field, const char* limit_name) {
  if (value >= 1 && value <= limit) return absl::OkStatus();
  return absl::InvalidArgumentError(absl::StrCat(field, " ", value, " is outside [1, ", limit,
                                                 "] (ServerLimits.", limit_name, ")"));
}

}  // namespace

PlanRunner::PlanRunner(const ModelRegistry* models, ThreadPool* isf_pool, ServiceMetrics* metrics,
                       PlannerDefaults defaults, LimitOptions limits)
    : models_(models),
      metrics_(metrics),
      planner_(isf_pool),
      defaults_(defaults),
      limits_(limits) {}

absl::StatusOr<PreparedPlan> PlanRunner::Prepare(const v1::PlanRequest& request,
                                                 std::string request_id, Clock::time_point arrival,
                                                 std::optional<Clock::time_point> deadline) const {
  PreparedPlan plan{.request_id = std::move(request_id), .arrival = arrival, .deadline = deadline};
  FITGRASP_ASSIGN_OR_RETURN(
      plan.request, convert::RequestFromProtoWithoutCloud(request, limits_.max_cloud_points));
  const ServicePlanRequest& r = plan.request;
  const ExplorerChoice explorer =
      r.explorer == ExplorerChoice::kServerDefault ? defaults_.explorer : r.explorer;
  if (explorer == ExplorerChoice::kRcnn && !models_->detector().loaded) {
    return absl::FailedPreconditionError(
        "explorer 'rcnn' needs a detector model and this server has none loaded "
        "(GetServerInfo.models); use EXPLORER_BASELINE or EXPLORER_AUTO");
  }
  FITGRASP_ASSIGN_OR_RETURN(plan.gripper, models_->Find(r.gripper));
  PlannerOptions base;
  base.max_grasps = defaults_.max_grasps;
  base.max_isf_runs = defaults_.max_isf_runs;
  base.time_budget_s = defaults_.time_budget_s;
  // The gripper file's planner defaults (checked when the gripper was loaded); the request's
  // own overrides win over them.
  FITGRASP_RETURN_IF_ERROR(ApplyGripperPlannerDefaults(plan.gripper->model().spec(), &base));
  auto options = ApplyOverrides(base, r.overrides, r.max_grasps);
  if (!options.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("overrides: ", options.status().message()));
  }
  plan.options = *std::move(options);
  // The limits hold for the options as finally set, whichever field set them.
  FITGRASP_RETURN_IF_ERROR(
      Within(plan.options.max_grasps, limits_.max_grasps, "max_grasps", "max_grasps"));
  FITGRASP_RETURN_IF_ERROR(
      Within(plan.options.max_isf_runs, limits_.max_isf_runs, "max_isf_runs", "max_isf_runs"));
  if (!(plan.options.time_budget_s > 0.0 &&
        plan.options.time_budget_s <= limits_.max_time_budget_s)) {
    return absl::InvalidArgumentError(absl::StrCat("time_budget_s ", plan.options.time_budget_s,
                                                   " is outside (0, ", limits_.max_time_budget_s,
                                                   "] s (ServerLimits.max_time_budget_s)"));
  }
  if (absl::Status valid = Validate(plan.options); !valid.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("planner settings: ", valid.message()));
  }
  plan.seed = r.seed.value_or(defaults_.seed);
  return plan;
}

absl::StatusOr<PlanReply> PlanRunner::Run(const PreparedPlan& plan, const v1::PlanRequest& request,
                                          const std::atomic<bool>& cancel,
                                          const GraspSink& on_grasp) const {
  const Clock::time_point started = Clock::now();
  const double queue_wait_s = Seconds(plan.arrival, started);
  metrics_->ObserveQueueWait(queue_wait_s);
  auto cloud = convert::CloudFromProto(request.cloud(), limits_.max_cloud_points);
  if (!cloud.ok()) {
    spdlog::info("[{}] plan refused: {}", plan.request_id, cloud.status().ToString());
    return cloud.status();
  }
  spdlog::debug("[{}] planning: gripper '{}', {} points in frame '{}', seed {}, waited {:.1f} ms",
                plan.request_id, plan.gripper->info().name, cloud->size(), cloud->frame_id,
                plan.seed, queue_wait_s * 1e3);
  PlanRequest core{.cloud = *std::move(cloud),
                   .roi_C = plan.request.roi_C,
                   .bin = plan.request.bin,
                   .seed = plan.seed,
                   .options = plan.options};
  const PlanControl control{.start = plan.arrival, .deadline = plan.deadline, .cancel = &cancel};
  std::vector<GraspCandidate> found;
  auto result = planner_.Plan(
      plan.gripper->model(), plan.gripper->volume(), core,
      [&](const GraspCandidate& g) {
        found.push_back(g);
        if (found.size() == 1) metrics_->ObserveFirstCandidate(g.found_after_s);
        on_grasp(g, static_cast<int>(found.size()) - 1);
      },
      control);
  if (!result.ok()) {
    spdlog::info("[{}] plan failed: {}", plan.request_id, result.status().ToString());
    metrics_->ObservePlan(Seconds(plan.arrival, Clock::now()),
                          cancel.load() ? "cancelled" : "error", 0, 0);
    return result.status();
  }
  PlanReply reply{.request_id = plan.request_id,
                  .gripper = plan.gripper->info().name,
                  .ranking = convert::RankingByFoundOrder(found, result->grasps),
                  .queue_wait_s = queue_wait_s};
  reply.result = *std::move(result);
  const PlanResult& r = reply.result;
  metrics_->ObservePlan(r.total_ms * 1e-3, r.stop_reason, r.isf_runs,
                        static_cast<int>(r.grasps.size()));
  spdlog::info(
      "[{}] planned: {} grasps, stop {}, {} ISF runs, first grasp {:.1f} ms, plan {:.1f} ms "
      "(queue {:.1f} ms, prepare {:.1f} ms, {} points)",
      plan.request_id, r.grasps.size(), r.stop_reason, r.isf_runs, r.first_grasp_ms, r.total_ms,
      queue_wait_s * 1e3, r.prepare_ms, r.input_points);
  if (r.stop_reason == "deadline") {
    // The client has given up: its call ends with DEADLINE_EXCEEDED whatever we send.
    return absl::DeadlineExceededError(
        absl::StrCat("the call's deadline passed after ", r.grasps.size(), " grasps"));
  }
  return reply;
}

}  // namespace fitgrasp::server
