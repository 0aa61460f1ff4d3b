#include "core/planning/tool_set_planner.h"

#include <algorithm>
#include <atomic>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/gripper/gripper_yaml.h"
#include "core/planning/planner_overrides.h"
#include "tests/testing/status_matchers.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

using ::testing::HasSubstr;

// A shipped gripper with its collision volume, loaded once per test binary.
struct Loaded {
  GripperModel gripper;
  std::optional<GripperCollisionVolume> volume;  // Points at `gripper`: made where it stays.
};

const Loaded& Shipped(const std::string& name) {
  static std::map<std::string, Loaded*>* loaded = new std::map<std::string, Loaded*>();
  auto it = loaded->find(name);
  if (it == loaded->end()) {
    auto* l = new Loaded{*LoadGripper(testing::SourcePath("grippers/" + name)), std::nullopt};
    l->volume.emplace(*GripperCollisionVolume::Create(l->gripper));
    it = loaded->emplace(name, l).first;
  }
  return *it->second;
}

// The tool of `name` with its YAML's planner defaults and a small, generous budget.
Tool ToolOf(const std::string& name, int max_grasps) {
  const Loaded& l = Shipped(name);
  Tool t{.gripper = &l.gripper, .collision = &*l.volume, .options = {}};
  EXPECT_THAT(ApplyGripperPlannerDefaults(l.gripper.spec(), &t.options), testing::IsOk());
  t.options.max_grasps = max_grasps;
  t.options.max_isf_runs = 80;
  t.options.short_list_isf_runs = 0;  // AShortMergedListPlansTheToolsAgain... turns it on.
  t.options.time_budget_s = 30.0;
  return t;
}

PlanRequest Request(PointCloud cloud, int max_grasps, uint64_t seed = 4) {
  PlanRequest request;
  request.cloud = std::move(cloud);
  request.seed = seed;
  request.options.max_grasps = max_grasps;
  return request;
}

// A 6 mm flat bar: grippers/plate's low pads hold it, flat_pad's tall ones hardly
// (GraspPlannerTest.LowPadsHoldAFlatBarThatTallPadsCannot). Together, every grasp of each is
// in one list, ranked as a plan ranks its own.
TEST(ToolSetPlannerTest, MergesEachGrippersGraspsIntoOneRankedList) {
  const GraspPlanner planner;
  const std::vector<Tool> tools = {ToolOf("flat_pad", 6), ToolOf("plate", 6)};
  const PlanRequest request = Request(testing::FlatBarOnTable(), 10);
  std::vector<int> streamed_tools;

  const auto set = PlanWithToolSet(
      planner, tools, request, [&](const GraspCandidate& g) { streamed_tools.push_back(g.tool); });

  ASSERT_TRUE(set.ok()) << set.status();
  ASSERT_EQ(set->per_tool.size(), 2u);
  const size_t flat = set->per_tool[0].grasps.size(), plate = set->per_tool[1].grasps.size();
  EXPECT_GE(plate, 5u);
  EXPECT_EQ(set->grasps.size(), std::min<size_t>(10, flat + plate));
  EXPECT_EQ(streamed_tools.size(), flat + plate);
  std::map<int, int> by_tool;
  for (size_t i = 0; i < set->grasps.size(); ++i) {
    const GraspCandidate& g = set->grasps[i];
    EXPECT_EQ(g.rank, static_cast<int>(i));
    ASSERT_TRUE(g.tool == 0 || g.tool == 1);
    ++by_tool[g.tool];
    // Each is one of its tool's own grasps, unchanged but for rank.
    bool found = false;
    for (const GraspCandidate& own : set->per_tool[static_cast<size_t>(g.tool)].grasps) {
      found = found || (own.X_CG.isApprox(g.X_CG) && own.width == g.width);
    }
    EXPECT_TRUE(found) << "grasp " << i;
    if (i > 0) {
      const GraspCandidate& before = set->grasps[i - 1];
      EXPECT_TRUE(before.clear_approach >= g.clear_approach);
      if (before.clear_approach == g.clear_approach) {
        EXPECT_GE(before.score, g.score);
      }
    }
  }
  EXPECT_GE(by_tool[1], 5);
  EXPECT_EQ(set->isf_runs, set->per_tool[0].isf_runs + set->per_tool[1].isf_runs);
  EXPECT_EQ(set->stop_reason, set->grasps.size() == 10 ? "max_grasps" : "tools_exhausted");
  EXPECT_GE(set->first_grasp_ms, 0.0);

  const auto again = PlanWithToolSet(planner, tools, request);  // Same seed, same list.
  ASSERT_TRUE(again.ok()) << again.status();
  ASSERT_EQ(again->grasps.size(), set->grasps.size());
  for (size_t i = 0; i < set->grasps.size(); ++i) {
    EXPECT_TRUE(again->grasps[i].X_CG.isApprox(set->grasps[i].X_CG)) << "grasp " << i;
    EXPECT_EQ(again->grasps[i].tool, set->grasps[i].tool);
  }
}

// Bore blades find nothing to open into on a shaft: the set gives exactly what the groove gripper
// gives alone, every grasp its (second) tool's. Also for a cloud without normals, which the set
// thins and gives normals once for both.
TEST(ToolSetPlannerTest, AGripperThatFitsNothingAddsNothing) {
  const GraspPlanner planner;
  const Tool groove = ToolOf("default", 4);
  PointCloud bare = testing::ShaftOnTable();
  bare.normals.resize(3, 0);
  for (const bool with_normals : {true, false}) {
    SCOPED_TRACE(with_normals ? "with normals" : "without normals");
    const PlanRequest request = Request(with_normals ? testing::ShaftOnTable() : bare, 4);
    PlanRequest alone_request = request;
    alone_request.options = groove.options;

    const auto set = PlanWithToolSet(planner, {ToolOf("bore", 4), groove}, request);
    const auto alone = planner.Plan(*groove.gripper, *groove.collision, alone_request);

    ASSERT_TRUE(set.ok()) << set.status();
    ASSERT_TRUE(alone.ok()) << alone.status();
    EXPECT_EQ(set->shared_prepare_ms > 0.0, !with_normals);
    EXPECT_TRUE(set->per_tool[0].grasps.empty());
    EXPECT_FALSE(set->per_tool[0].no_grasp_reason.empty());
    EXPECT_EQ(set->per_tool[1].input_points, request.cloud.size());
    ASSERT_GE(alone->grasps.size(), 1u);
    ASSERT_EQ(set->grasps.size(), alone->grasps.size());
    for (size_t i = 0; i < alone->grasps.size(); ++i) {
      EXPECT_EQ(set->grasps[i].tool, 1);
      EXPECT_TRUE(set->grasps[i].X_CG.isApprox(alone->grasps[i].X_CG)) << "grasp " << i;
      EXPECT_EQ(set->grasps[i].width, alone->grasps[i].width);
    }
  }
}

// Each tool first plans to its max_isf_runs. Only when the merged list is short do the tools
// that ran out of runs plan again, to their short_list_isf_runs: the same seed repeats their
// first runs, so every first-round grasp is kept, and none is streamed twice.
TEST(ToolSetPlannerTest, AShortMergedListPlansTheToolsAgainToTheirShortListBudget) {
  const GraspPlanner planner;
  std::vector<Tool> tools = {ToolOf("flat_pad", 30), ToolOf("plate", 30)};
  for (Tool& t : tools) {
    t.options.max_isf_runs = 24;
    t.options.short_list_isf_runs = 72;
    t.options.skip_seeds_near_grasps = 0.0;  // Every proposed seed runs: the run counts are exact.
  }
  std::vector<Tool> first_round = tools;
  for (Tool& t : first_round) t.options.short_list_isf_runs = 0;
  std::vector<Tool> filled = tools;
  const PlanRequest request = Request(testing::FlatBarOnTable(), 60);  // Never filled.
  std::vector<GraspCandidate> streamed;

  const auto set = PlanWithToolSet(planner, tools, request,
                                   [&](const GraspCandidate& g) { streamed.push_back(g); });
  const auto before = PlanWithToolSet(planner, first_round, request);
  const auto full = PlanWithToolSet(planner, filled, Request(testing::FlatBarOnTable(), 1));

  ASSERT_TRUE(set.ok() && before.ok() && full.ok());
  EXPECT_TRUE(set->short_list_round);
  EXPECT_FALSE(before->short_list_round);
  size_t grasps = 0;
  for (size_t t = 0; t < tools.size(); ++t) {
    SCOPED_TRACE(tools[t].gripper->name());
    const PlanResult& now = set->per_tool[t];
    const PlanResult& then = before->per_tool[t];
    EXPECT_EQ(then.isf_runs, 24);
    EXPECT_EQ(now.isf_runs, 72);
    EXPECT_TRUE(now.short_list_runs);
    ASSERT_GE(now.grasps.size(), then.grasps.size());
    for (const GraspCandidate& g : then.grasps) {
      EXPECT_TRUE(std::any_of(now.grasps.begin(), now.grasps.end(), [&](const GraspCandidate& h) {
        return h.X_CG.isApprox(g.X_CG, 1e-12);
      }));
    }
    grasps += now.grasps.size();
  }
  EXPECT_GT(grasps, before->grasps.size());
  EXPECT_EQ(set->isf_runs, 2 * 24 + 2 * 72);
  EXPECT_EQ(streamed.size(), grasps);  // Each grasp once, the repeated first round's too.
  for (size_t i = 0; i < streamed.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      EXPECT_FALSE(streamed[i].tool == streamed[j].tool &&
                   streamed[i].X_CG.isApprox(streamed[j].X_CG, 1e-12))
          << "grasp " << i << " streamed twice";
    }
  }
  EXPECT_EQ(full->grasps.size(), 1u);  // Filled in the first round: no second.
  EXPECT_FALSE(full->short_list_round);
  EXPECT_EQ(full->isf_runs, full->per_tool[0].isf_runs + full->per_tool[1].isf_runs);
}

TEST(ToolSetPlannerTest, APassedDeadlinePlansNoToolAndSaysSo) {
  const GraspPlanner planner;
  PlanControl control;
  control.deadline = control.start;
  std::atomic<bool> cancel{true};
  PlanControl cancelled;
  cancelled.cancel = &cancel;
  const std::vector<Tool> tools = {ToolOf("default", 4), ToolOf("pin", 4)};

  const auto late =
      PlanWithToolSet(planner, tools, Request(testing::ShaftOnTable(), 4), {}, control);
  const auto off =
      PlanWithToolSet(planner, tools, Request(testing::ShaftOnTable(), 4), {}, cancelled);

  ASSERT_TRUE(late.ok()) << late.status();
  EXPECT_EQ(late->stop_reason, "deadline");
  EXPECT_TRUE(late->grasps.empty());
  EXPECT_EQ(late->isf_runs, 0);
  EXPECT_FALSE(late->no_grasp_reason.empty());
  ASSERT_TRUE(off.ok()) << off.status();
  EXPECT_EQ(off->stop_reason, "cancelled");
  EXPECT_EQ(off->isf_runs, 0);
  // Every gripper keeps its entry, in the set's order, saying it was not planned.
  for (const auto* set : {&*late, &*off}) {
    ASSERT_EQ(set->per_tool.size(), tools.size());
    for (const PlanResult& p : set->per_tool) {
      EXPECT_EQ(p.stop_reason, "not_run");
      EXPECT_EQ(p.isf_runs, 0);
      EXPECT_THAT(p.no_grasp_reason, ::testing::HasSubstr("not planned"));
    }
  }
  EXPECT_THAT(late->no_grasp_reason, ::testing::HasSubstr("deadline passed"));
  EXPECT_THAT(off->no_grasp_reason, ::testing::HasSubstr("cancelled"));
}

// Cancelled while the first gripper plans: it stops "cancelled" with what it found, and the
// second, never reached, is listed "not_run".
TEST(ToolSetPlannerTest, AToolSetCancelledMidwayListsTheGrippersItNeverReached) {
  const GraspPlanner planner;
  std::atomic<bool> cancel{false};
  PlanControl control;
  control.cancel = &cancel;
  // Room for more grasps than the first batch can give, so the cancel is what stops it.
  const std::vector<Tool> tools = {ToolOf("default", 40), ToolOf("pin", 40)};
  int streamed = 0;
  const GraspCallback stop_after_first = [&](const GraspCandidate& g) {
    EXPECT_EQ(g.tool, 0);
    ++streamed;
    cancel = true;
  };

  const auto set = PlanWithToolSet(planner, tools, Request(testing::ShaftOnTable(), 40),
                                   stop_after_first, control);

  ASSERT_TRUE(set.ok()) << set.status();
  ASSERT_GE(streamed, 1);
  EXPECT_EQ(set->stop_reason, "cancelled");
  ASSERT_EQ(set->per_tool.size(), 2u);
  EXPECT_EQ(set->per_tool[0].stop_reason, "cancelled");
  EXPECT_GT(set->per_tool[0].isf_runs, 0);
  EXPECT_EQ(set->per_tool[1].stop_reason, "not_run");
  EXPECT_EQ(set->per_tool[1].isf_runs, 0);
  EXPECT_TRUE(set->per_tool[1].grasps.empty());
  EXPECT_EQ(set->isf_runs, set->per_tool[0].isf_runs);
  for (const GraspCandidate& g : set->grasps) EXPECT_EQ(g.tool, 0);
}

TEST(ToolSetPlannerTest, BadToolSetsAreErrorsNamingTheGripper) {
  const GraspPlanner planner;
  const PlanRequest request = Request(testing::ShaftOnTable(), 4);
  Tool bad = ToolOf("pin", 4);
  bad.options.max_isf_runs = 0;
  Tool missing = ToolOf("default", 4);
  missing.collision = nullptr;
  PlanRequest none_wanted = request;
  none_wanted.options.max_grasps = 0;

  const auto empty = PlanWithToolSet(planner, {}, request);
  const auto bad_options = PlanWithToolSet(planner, {ToolOf("default", 4), bad}, request);
  const auto no_volume = PlanWithToolSet(planner, {missing}, request);
  const auto zero = PlanWithToolSet(planner, {ToolOf("default", 4)}, none_wanted);

  EXPECT_EQ(empty.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(bad_options.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(bad_options.status().message()), HasSubstr("gripper 'pin'"));
  EXPECT_THAT(std::string(bad_options.status().message()), HasSubstr("max_isf_runs"));
  EXPECT_EQ(no_volume.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(zero.status().message()), HasSubstr("max_grasps must be >= 1, got 0"));
}

}  // namespace
}  // namespace fitgrasp
