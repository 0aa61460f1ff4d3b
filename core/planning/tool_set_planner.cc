#include "core/planning/tool_set_planner.h"

#include <algorithm>
#include <chrono>
#include <utility>

#include "absl/strings/str_cat.h"

#include "core/geometry/cloud_validation.h"

namespace fitgrasp {
namespace {

// Whether every tool prepares a cloud without normals alike: thinned on one voxel, normals
// estimated with the same options.
bool SamePreparation(const std::vector<Tool>& tools) {
  const ScenePreparationOptions& a = tools.front().options.scene;
  return std::all_of(tools.begin(), tools.end(), [&a](const Tool& t) {
    return t.options.scene.voxel == a.voxel && t.options.scene.normals == a.normals;
  });
}

}  // namespace

absl::StatusOr<ToolSetPlanResult> PlanWithToolSet(const GraspPlanner& planner,
                                                  const std::vector<Tool>& tools,
                                                  const PlanRequest& request,
                                                  const GraspCallback& on_grasp,
                                                  const PlanControl& control) {
  using Clock = std::chrono::steady_clock;
  if (tools.empty()) return absl::InvalidArgumentError("a tool set needs at least one gripper");
  if (request.options.max_grasps < 1) {
    return absl::InvalidArgumentError(
        absl::StrCat("max_grasps must be >= 1, got ", request.options.max_grasps));
  }
  for (size_t t = 0; t < tools.size(); ++t) {
    if (tools[t].gripper == nullptr || tools[t].collision == nullptr) {
      return absl::InvalidArgumentError(
          absl::StrCat("tool ", t, " has no gripper model or collision volume"));
    }
    if (absl::Status s = Validate(tools[t].options); !s.ok()) {
      return absl::Status(s.code(),
                          absl::StrCat("gripper '", tools[t].gripper->name(), "': ", s.message()));
    }
  }
  const auto ms_since = [&control](Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(t - control.start).count();
  };
  ToolSetPlanResult out;
  // A cloud without normals: thin it and estimate them once (PlanningScene::Build's first step),
  // then every tool takes it as it is.
  PlanRequest r = request;
  const bool share = tools.size() > 1 && !request.cloud.has_normals() && SamePreparation(tools);
  if (share) {
    const ScenePreparationOptions& scene = tools.front().options.scene;
    if (absl::Status valid = ValidateSceneCloud(request.cloud, scene.limits); !valid.ok()) {
      return valid;
    }
    const auto t0 = Clock::now();
    absl::StatusOr<PointCloud> cloud = ThinWithNormals(request.cloud, scene, planner.pool());
    if (!cloud.ok()) return cloud.status();
    r.cloud = *std::move(cloud);
    out.shared_prepare_ms = ms_since(Clock::now()) - ms_since(t0);
  }
  bool cut_short = false;
  int empty_bins = 0;
  // Plans tool t with `options`; its first `repeated` grasps were streamed before (a second
  // round repeats the first round's runs) and are not passed on again.
  const auto plan_tool = [&](size_t t, const PlannerOptions& options,
                             size_t repeated) -> absl::StatusOr<PlanResult> {
    r.options = options;
    if (share) r.options.scene.voxel = 0.0;  // Thinned already.
    const PlanControl own{
        .start = Clock::now(), .deadline = control.deadline, .cancel = control.cancel};
    const double offset_s = ms_since(own.start) * 1e-3;
    size_t streamed = 0;
    const GraspCallback stamp = [&](const GraspCandidate& found) {
      if (streamed++ < repeated) return;
      GraspCandidate g = found;
      g.tool = static_cast<int>(t);
      g.found_after_s += offset_s;
      if (out.first_grasp_ms < 0.0) out.first_grasp_ms = g.found_after_s * 1e3;
      if (on_grasp) on_grasp(g);
    };
    absl::StatusOr<PlanResult> plan =
        planner.Plan(*tools[t].gripper, *tools[t].collision, r, stamp, own);
    if (!plan.ok()) {
      return absl::Status(plan.status().code(), absl::StrCat("gripper '", tools[t].gripper->name(),
                                                             "': ", plan.status().message()));
    }
    for (GraspCandidate& g : plan->grasps) {
      g.tool = static_cast<int>(t);
      g.found_after_s += offset_s;
    }
    out.isf_runs += plan->isf_runs;
    plan->input_points = request.cloud.size();
    return plan;
  };
  const auto stop_now = [&] {
    const bool cancelled = control.cancel != nullptr && control.cancel->load();
    if (!cut_short && (cancelled || (control.deadline && Clock::now() >= *control.deadline))) {
      out.stop_reason = cancelled ? "cancelled" : "deadline";
      cut_short = true;
    }
    return cut_short;
  };
  // First round: each tool up to its max_isf_runs. Going on for a tool that is short on its own
  // would triple the runs of every tool that does not fit the part.
  for (size_t t = 0; t < tools.size(); ++t) {
    if (stop_now()) {
      // A tool the call never reached still gets its entry, so per_tool lines up with tools.
      PlanResult skipped;
      skipped.stop_reason = "not_run";
      skipped.input_points = request.cloud.size();
      skipped.no_grasp_reason = out.stop_reason == "cancelled"
                                    ? "not planned: the call was cancelled before its turn"
                                    : "not planned: the call's deadline passed before its turn";
      out.per_tool.push_back(std::move(skipped));
      continue;
    }
    PlannerOptions first = tools[t].options;
    first.short_list_isf_runs = 0;
    absl::StatusOr<PlanResult> plan = plan_tool(t, first, 0);
    if (!plan.ok()) return plan.status();
    if (plan->stop_reason == "cancelled" || plan->stop_reason == "deadline") {
      out.stop_reason = plan->stop_reason;
      cut_short = true;
    }
    out.per_tool.push_back(*std::move(plan));
  }
  // Second round, only when the merged list is short: every tool that ran out of ISF runs (or of
  // seeds: skipped ones count against the budget) plans again to its short_list_isf_runs. The
  // same seed repeats its first runs, so the new plan holds the old one's grasps (kept if a
  // deadline cuts the new one shorter).
  const auto merged_size = [&] {
    size_t n = 0;
    for (const PlanResult& p : out.per_tool) n += p.grasps.size();
    return n;
  };
  if (!cut_short && static_cast<int>(merged_size()) < request.options.max_grasps) {
    for (size_t t = 0; t < tools.size(); ++t) {
      const PlanResult& before = out.per_tool[t];
      if ((before.stop_reason != "isf_budget" && before.stop_reason != "explorer_exhausted") ||
          tools[t].options.short_list_isf_runs <= tools[t].options.max_isf_runs) {
        continue;
      }
      if (stop_now()) break;
      absl::StatusOr<PlanResult> plan = plan_tool(t, tools[t].options, before.grasps.size());
      if (!plan.ok()) return plan.status();
      out.short_list_round = true;
      if (plan->stop_reason == "cancelled" || plan->stop_reason == "deadline") {
        out.stop_reason = plan->stop_reason;
        cut_short = true;
      }
      if (plan->grasps.size() >= before.grasps.size()) out.per_tool[t] = *std::move(plan);
    }
  }
  std::vector<GraspCandidate> all;
  for (const PlanResult& p : out.per_tool) {
    all.insert(all.end(), p.grasps.begin(), p.grasps.end());
    if (p.stop_reason == "empty_bin") ++empty_bins;
  }
  // Each tool's list is already best first; a stable sort on the same key keeps, among equals,
  // the tools' order and each tool's own order.
  std::stable_sort(all.begin(), all.end(), [](const GraspCandidate& a, const GraspCandidate& b) {
    if (a.clear_approach != b.clear_approach) return a.clear_approach;
    return a.score > b.score;
  });
  if (static_cast<int>(all.size()) > request.options.max_grasps) {
    all.resize(static_cast<size_t>(request.options.max_grasps));
  }
  for (size_t i = 0; i < all.size(); ++i) all[i].rank = static_cast<int>(i);
  out.grasps = std::move(all);
  if (static_cast<int>(out.grasps.size()) == request.options.max_grasps) {
    out.stop_reason = "max_grasps";
  } else if (!cut_short) {
    out.stop_reason =
        empty_bins == static_cast<int>(tools.size()) ? "empty_bin" : "tools_exhausted";
  }
  if (out.grasps.empty()) {
    for (size_t t = 0; t < out.per_tool.size(); ++t) {
      absl::StrAppend(&out.no_grasp_reason, t == 0 ? "" : "; ", tools[t].gripper->name(), ": ",
                      out.per_tool[t].no_grasp_reason);
    }
  }
  out.total_ms = ms_since(Clock::now());
  return out;
}

}  // namespace fitgrasp
