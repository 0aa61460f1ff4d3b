#include "server/plan_runner.h"

#include <spdlog/spdlog.h>

#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"

#include "core/common/status_macros.h"
#include "core/planning/planner_overrides.h"
#include "core/planning/tool_set_planner.h"
#include "proto/convert/convert.h"

namespace fitgrasp::server {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

absl::Status Within(int value, int lowest, int limit, const char* field, const char* limit_name) {
  if (value >= lowest && value <= limit) return absl::OkStatus();
  return absl::InvalidArgumentError(absl::StrCat(field, " ", value, " is outside [", lowest, ", ",
                                                 limit, "] (ServerLimits.", limit_name, ")"));
}

// The grippers a request plans with: its tool set, checked against the server's limit, or its
// one gripper (empty = the default).
absl::StatusOr<std::vector<std::string>> GripperNames(const ServicePlanRequest& r,
                                                      int max_tool_set) {
  if (r.tool_set.empty()) return std::vector<std::string>{r.gripper};
  if (static_cast<int>(r.tool_set.size()) > max_tool_set) {
    return absl::InvalidArgumentError(absl::StrCat("tool_set names ", r.tool_set.size(),
                                                   " grippers; this server's limit is ",
                                                   max_tool_set, " (ServerLimits.max_tool_set)"));
  }
  if (!r.gripper.empty()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "PlanRequest.gripper '", r.gripper, "' and tool_set [", absl::StrJoin(r.tool_set, ", "),
        "] are both set; name a tool set's grippers in tool_set only"));
  }
  for (size_t i = 0; i < r.tool_set.size(); ++i) {
    if (r.tool_set[i].empty()) {
      return absl::InvalidArgumentError(
          absl::StrCat("tool_set[", i, "] is empty: name a gripper (GripperInfo.name)"));
    }
    for (size_t j = 0; j < i; ++j) {
      if (r.tool_set[j] == r.tool_set[i]) {
        return absl::InvalidArgumentError(absl::StrCat("tool_set names gripper '", r.tool_set[i],
                                                       "' twice (tool_set[", j, "] and [", i,
                                                       "])"));
      }
    }
  }
  return r.tool_set;
}

}  // namespace

PlanRunner::PlanRunner(const ModelRegistry* models, ThreadPool* isf_pool, ServiceMetrics* metrics,
                       PlannerDefaults defaults, LimitOptions limits)
    : models_(models),
      metrics_(metrics),
      planner_(isf_pool),
      defaults_(defaults),
      limits_(limits) {}

absl::StatusOr<PreparedTool> PlanRunner::PrepareTool(const std::string& name,
                                                     const ServicePlanRequest& r) const {
  PreparedTool tool;
  FITGRASP_ASSIGN_OR_RETURN(tool.gripper, models_->Find(name));
  PlannerOptions base;
  base.max_grasps = defaults_.max_grasps;
  base.max_isf_runs = defaults_.max_isf_runs;
  base.time_budget_s = defaults_.time_budget_s;
  // The gripper file's planner defaults (checked when the gripper was loaded); the request's
  // own overrides win over them.
  FITGRASP_RETURN_IF_ERROR(ApplyGripperPlannerDefaults(tool.gripper->model().spec(), &base));
  auto options = ApplyOverrides(base, r.overrides, r.max_grasps);
  if (!options.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("overrides: ", options.status().message()));
  }
  tool.options = *std::move(options);
  // The limits hold for the options as finally set, whichever field set them.
  FITGRASP_RETURN_IF_ERROR(
      Within(tool.options.max_grasps, 1, limits_.max_grasps, "max_grasps", "max_grasps"));
  FITGRASP_RETURN_IF_ERROR(
      Within(tool.options.max_isf_runs, 1, limits_.max_isf_runs, "max_isf_runs", "max_isf_runs"));
  // 0 (or at most max_isf_runs) plans no short list.
  FITGRASP_RETURN_IF_ERROR(Within(tool.options.short_list_isf_runs, 0, limits_.max_isf_runs,
                                  "short_list_isf_runs", "max_isf_runs"));
  if (!(tool.options.time_budget_s > 0.0 &&
        tool.options.time_budget_s <= limits_.max_time_budget_s)) {
    return absl::InvalidArgumentError(absl::StrCat("time_budget_s ", tool.options.time_budget_s,
                                                   " is outside (0, ", limits_.max_time_budget_s,
                                                   "] s (ServerLimits.max_time_budget_s)"));
  }
  if (absl::Status valid = Validate(tool.options); !valid.ok()) {
    return absl::InvalidArgumentError(absl::StrCat("planner settings: ", valid.message()));
  }
  return tool;
}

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
  FITGRASP_ASSIGN_OR_RETURN(const std::vector<std::string> names,
                            GripperNames(r, limits_.max_tool_set));
  for (size_t i = 0; i < names.size(); ++i) {
    absl::StatusOr<PreparedTool> tool = PrepareTool(names[i], r);
    if (!tool.ok() && plan.tool_set()) {
      return absl::Status(tool.status().code(), absl::StrCat("tool_set[", i, "] '", names[i],
                                                             "': ", tool.status().message()));
    }
    if (!tool.ok()) return tool.status();
    plan.tools.push_back(*std::move(tool));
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
  FITGRASP_DEMAND(!plan.tools.empty());
  std::vector<std::string> names;
  for (const PreparedTool& t : plan.tools) names.push_back(t.gripper->info().name);
  const std::string grippers = absl::StrJoin(names, ",");
  spdlog::debug("[{}] planning: {} '{}', {} points in frame '{}', seed {}, waited {:.1f} ms",
                plan.request_id, plan.tool_set() ? "tool set" : "gripper", grippers, cloud->size(),
                cloud->frame_id, plan.seed, queue_wait_s * 1e3);
  // A tool set's request options give only the merged list's max_grasps (the same for every
  // tool: server default or the request's).
  PlanRequest core{.cloud = *std::move(cloud),
                   .roi_C = plan.request.roi_C,
                   .bin = plan.request.bin,
                   .seed = plan.seed,
                   .options = plan.tools.front().options};
  const PlanControl control{.start = plan.arrival, .deadline = plan.deadline, .cancel = &cancel};
  std::vector<GraspCandidate> found;
  const GraspCallback sink = [&](const GraspCandidate& g) {
    FITGRASP_DEMAND(g.tool >= 0 && static_cast<size_t>(g.tool) < names.size());
    found.push_back(g);
    if (found.size() == 1) metrics_->ObserveFirstCandidate(g.found_after_s);
    on_grasp(g, static_cast<int>(found.size()) - 1, names[static_cast<size_t>(g.tool)]);
  };
  absl::StatusOr<PlanReply> planned;
  if (plan.tool_set()) {
    std::vector<Tool> tools;
    for (const PreparedTool& t : plan.tools) {
      tools.push_back({.gripper = &t.gripper->model(),
                       .collision = &t.gripper->volume(),
                       .options = t.options});
    }
    auto set = PlanWithToolSet(planner_, tools, core, sink, control);
    planned = set.ok() ? absl::StatusOr<PlanReply>(ToolSetReply(*set, names)) : set.status();
  } else {
    const LoadedGripper& gripper = *plan.tools.front().gripper;
    auto result = planner_.Plan(gripper.model(), gripper.volume(), core, sink, control);
    if (!result.ok()) {
      planned = result.status();
    } else {
      planned = PlanReply{.gripper = grippers, .tools = names, .result = *std::move(result)};
    }
  }
  if (!planned.ok()) {
    spdlog::info("[{}] plan failed: {}", plan.request_id, planned.status().ToString());
    metrics_->ObservePlan(Seconds(plan.arrival, Clock::now()),
                          cancel.load() ? "cancelled" : "error", 0, 0);
    return planned.status();
  }
  PlanReply& reply = *planned;
  reply.request_id = plan.request_id;
  reply.ranking = convert::RankingByFoundOrder(found, reply.result.grasps);
  reply.queue_wait_s = queue_wait_s;
  const PlanResult& r = reply.result;
  metrics_->ObservePlan(r.total_ms * 1e-3, r.stop_reason, r.isf_runs,
                        static_cast<int>(found.size()));
  spdlog::info(
      "[{}] planned with {} '{}': {} grasps, stop {}, {} ISF runs, first grasp {:.1f} ms, plan "
      "{:.1f} ms (queue {:.1f} ms, prepare {:.1f} ms, {} points)",
      plan.request_id, plan.tool_set() ? "tool set" : "gripper", grippers, r.grasps.size(),
      r.stop_reason, r.isf_runs, r.first_grasp_ms, r.total_ms, queue_wait_s * 1e3, r.prepare_ms,
      r.input_points);
  if (r.stop_reason == "deadline") {
    // The client has given up: its call ends with DEADLINE_EXCEEDED whatever we send.
    return absl::DeadlineExceededError(
        absl::StrCat("the call's deadline passed after ", r.grasps.size(), " grasps"));
  }
  return planned;
}

}  // namespace fitgrasp::server
