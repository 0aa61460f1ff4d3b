// Integration tests of planning through fitgrasp-server (the real binary on 127.0.0.1, ephemeral
// ports): streaming and unary plans through the client, the same grasps in the same order as the
// in-process planner, cancellation, deadlines and admission control under a burst.
#include <signal.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include "client/grasp_client.h"
#include "core/gripper/gripper_yaml.h"
#include "core/planning/grasp_planner.h"
#include "core/planning/planner_overrides.h"
#include "core/planning/tool_set_planner.h"
#include "proto/convert/convert.h"
#include "tests/server/server_process.h"
#include "tests/testing/status_matchers.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp {
namespace {

using ::testing::HasSubstr;
using testing::IsOk;
using testing::StatusIs;

using Clock = std::chrono::steady_clock;

// The shaft on the table of the planner's own tests: quick to plan, several distinct grasps.
ServicePlanRequest ShaftRequest(uint64_t seed = 7) {
  ServicePlanRequest request;
  request.cloud = testing::ShaftOnTable();
  request.seed = seed;
  request.max_grasps = 5;
  request.overrides.max_isf_runs = 120;
  request.overrides.time_budget_s = 60.0;
  return request;
}

// A 6 mm flat bar that the plate pads hold and the flat pads hardly: a tool set of the two
// finds grasps of both (ToolSetPlannerTest.MergesEachGrippersGraspsIntoOneRankedList).
ServicePlanRequest ToolSetRequest() {
  ServicePlanRequest request = ShaftRequest(4);
  request.cloud = testing::FlatBarOnTable();
  request.tool_set = {"flat_pad", "plate"};
  request.max_grasps = 8;
  request.overrides.max_isf_runs = 80;
  return request;
}

// A shipped gripper as the server loads it from grippers/, with its collision volume.
struct ShippedGripper {
  GripperModel model;
  std::optional<GripperCollisionVolume> volume;  // Points into `model`: built where it stays.
};

// `request` planned in-process as the server plans a tool set: each gripper with its YAML's
// planner defaults, then the request's overrides; the grasps found go to `found`.
absl::StatusOr<ToolSetPlanResult> PlanToolSetInProcess(const ServicePlanRequest& request,
                                                       std::vector<GraspCandidate>* found) {
  std::vector<std::unique_ptr<ShippedGripper>> grippers;
  std::vector<Tool> tools;
  for (const std::string& name : request.tool_set) {
    auto model = LoadGripper(testing::SourcePath("grippers/" + name + "/gripper.yaml"));
    if (!model.ok()) return model.status();
    grippers.push_back(std::make_unique<ShippedGripper>(ShippedGripper{*std::move(model), {}}));
    auto volume = GripperCollisionVolume::Create(grippers.back()->model);
    if (!volume.ok()) return volume.status();
    grippers.back()->volume.emplace(*std::move(volume));
    PlannerOptions base;
    if (absl::Status s = ApplyGripperPlannerDefaults(grippers.back()->model.spec(), &base);
        !s.ok()) {
      return s;
    }
    auto options = ApplyOverrides(base, request.overrides, request.max_grasps);
    if (!options.ok()) return options.status();
    tools.push_back({.gripper = &grippers.back()->model,
                     .collision = &*grippers.back()->volume,
                     .options = *options});
  }
  PlanRequest local{.cloud = convert::RoundToWirePrecision(request.cloud),
                    .seed = *request.seed,
                    .options = tools.front().options};
  ThreadPool pool(2);
  return PlanWithToolSet(GraspPlanner(&pool), tools, local,
                         [&](const GraspCandidate& g) { found->push_back(g); });
}

// A plan that runs until its time budget unless cancelled.
ServicePlanRequest LongRequest(double time_budget_s) {
  ServicePlanRequest request = ShaftRequest();
  request.max_grasps = 1000;
  request.overrides.max_isf_runs = 100'000;
  request.overrides.time_budget_s = time_budget_s;
  return request;
}

// Polls the server's metrics until `metric` reaches `value` (or `timeout_s` passes).
double WaitForMetric(const testing::ServerProcess& server, const std::string& metric,
                     const std::map<std::string, std::string>& labels, double value,
                     double timeout_s) {
  const Clock::time_point end =
      Clock::now() + std::chrono::milliseconds(static_cast<int>(timeout_s * 1e3));
  double current = -1.0;
  while (Clock::now() < end) {
    const auto text = server.ScrapeMetrics();
    if (text.ok()) current = testing::MetricValue(*text, metric, labels);
    if (current == value) return current;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return current;
}

// One server for the suite; a client (one channel) per test.
class ServerPlanTest : public testing::SharedServerTest {
 protected:
  void SetUp() override {
    SharedServerTest::SetUp();
    if (HasFatalFailure()) return;
    auto created = client::GraspClient::Create({.target = server().address()});
    ASSERT_THAT(created, IsOk());
    client_ = *std::move(created);
  }

  std::unique_ptr<client::GraspClient> client_;
};

TEST_F(ServerPlanTest, StreamsGraspsThroughTheClient) {
  std::vector<GraspCandidate> streamed;

  const auto reply =
      client_->PlanGrasps(ShaftRequest(), [&](const GraspCandidate& g) { streamed.push_back(g); });

  ASSERT_THAT(reply, IsOk());
  ASSERT_GE(reply->result.grasps.size(), 1u) << reply->result.no_grasp_reason;
  EXPECT_EQ(streamed.size(), reply->result.grasps.size());
  EXPECT_FALSE(reply->request_id.empty());
  EXPECT_EQ(reply->gripper, "default");
  for (size_t i = 0; i < reply->result.grasps.size(); ++i) {
    const GraspCandidate& g = reply->result.grasps[i];
    EXPECT_EQ(g.rank, static_cast<int>(i));
    EXPECT_TRUE(g.collision_free);
    EXPECT_NEAR(g.width, 0.020, 0.001);
    if (i > 0) {
      EXPECT_GE(reply->result.grasps[i - 1].score, g.score);
    }
  }
  for (size_t i = 1; i < streamed.size(); ++i) {
    EXPECT_LE(streamed[i - 1].found_after_s, streamed[i].found_after_s);
  }
}

TEST_F(ServerPlanTest, AnEmptyBinIsZeroGraspsAndItsReasonNotAnError) {
  // The cell's last pick: the bin floor in view, nothing on it.
  ServicePlanRequest request = ShaftRequest();
  request.cloud = testing::TableOnly();
  request.bin = testing::BinOnTable();
  int streamed = 0;

  const auto reply = client_->PlanGrasps(request, [&](const GraspCandidate&) { ++streamed; });

  ASSERT_THAT(reply, IsOk());
  EXPECT_EQ(streamed, 0);
  EXPECT_TRUE(reply->result.grasps.empty());
  EXPECT_EQ(reply->result.stop_reason, "empty_bin");
  EXPECT_THAT(reply->result.no_grasp_reason, HasSubstr("nothing to grasp above the bin floor"));
}

TEST_F(ServerPlanTest, StreamedOrderMatchesTheInProcessPlanner) {
  const ServicePlanRequest request = ShaftRequest(11);
  PlanRequest local;
  local.cloud = convert::RoundToWirePrecision(request.cloud);
  local.seed = *request.seed;
  PlannerOptions base;  // As the server: the gripper's YAML planner section, then overrides.
  ASSERT_THAT(ApplyGripperPlannerDefaults(testing::DefaultGripper().spec(), &base), IsOk());
  const auto options = ApplyOverrides(base, request.overrides, request.max_grasps);
  ASSERT_THAT(options, IsOk());
  local.options = *options;
  const auto volume = GripperCollisionVolume::Create(testing::DefaultGripper());
  ASSERT_THAT(volume, IsOk());
  ThreadPool pool(2);
  std::vector<GraspCandidate> expected;
  const auto in_process =
      GraspPlanner(&pool).Plan(testing::DefaultGripper(), *volume, local,
                               [&](const GraspCandidate& g) { expected.push_back(g); });
  ASSERT_THAT(in_process, IsOk());
  std::vector<GraspCandidate> streamed;

  const auto reply =
      client_->PlanGrasps(request, [&](const GraspCandidate& g) { streamed.push_back(g); });

  ASSERT_THAT(reply, IsOk());
  ASSERT_EQ(streamed.size(), expected.size());
  ASSERT_GE(streamed.size(), 2u);
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(streamed[i].seed_index, expected[i].seed_index) << "grasp " << i;
    EXPECT_TRUE(streamed[i].X_CG.isApprox(expected[i].X_CG, 1e-9)) << "grasp " << i;
    EXPECT_DOUBLE_EQ(streamed[i].width, expected[i].width);
    EXPECT_DOUBLE_EQ(streamed[i].score, expected[i].score);
  }
  ASSERT_EQ(reply->result.grasps.size(), in_process->grasps.size());
  for (size_t i = 0; i < in_process->grasps.size(); ++i) {
    EXPECT_EQ(reply->result.grasps[i].seed_index, in_process->grasps[i].seed_index);
  }
  EXPECT_EQ(reply->result.isf_runs, in_process->isf_runs);
  EXPECT_EQ(reply->result.stop_reason, in_process->stop_reason);
}

TEST_F(ServerPlanTest, ToolSetPlanMatchesPlanWithToolSetInProcess) {
  const ServicePlanRequest request = ToolSetRequest();
  std::vector<GraspCandidate> expected;
  const auto in_process = PlanToolSetInProcess(request, &expected);
  ASSERT_THAT(in_process, IsOk());
  std::vector<GraspCandidate> streamed;

  const auto reply =
      client_->PlanGrasps(request, [&](const GraspCandidate& g) { streamed.push_back(g); });

  ASSERT_THAT(reply, IsOk());
  EXPECT_EQ(reply->gripper, "flat_pad,plate");
  EXPECT_EQ(reply->tools, request.tool_set);
  ASSERT_EQ(streamed.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(streamed[i].tool, expected[i].tool) << "grasp " << i;
    EXPECT_EQ(streamed[i].seed_index, expected[i].seed_index) << "grasp " << i;
    EXPECT_TRUE(streamed[i].X_CG.isApprox(expected[i].X_CG, 1e-9)) << "grasp " << i;
  }
  const std::vector<GraspCandidate>& ranked = in_process->grasps;
  ASSERT_EQ(reply->result.grasps.size(), ranked.size());
  std::set<int> tools_kept;
  for (size_t i = 0; i < ranked.size(); ++i) {
    const GraspCandidate& g = reply->result.grasps[i];
    EXPECT_EQ(g.tool, ranked[i].tool) << "rank " << i;
    EXPECT_TRUE(g.X_CG.isApprox(ranked[i].X_CG, 1e-9)) << "rank " << i;
    EXPECT_DOUBLE_EQ(g.width, ranked[i].width) << "rank " << i;
    tools_kept.insert(g.tool);
  }
  EXPECT_EQ(tools_kept.size(), 2u) << "the scene should give grasps of both grippers";
  EXPECT_EQ(reply->result.stop_reason, in_process->stop_reason);
  EXPECT_EQ(reply->result.isf_runs, in_process->isf_runs);
  ASSERT_EQ(reply->per_gripper.size(), 2u);
  for (size_t t = 0; t < 2; ++t) {
    EXPECT_EQ(reply->per_gripper[t].gripper, request.tool_set[t]);
    EXPECT_EQ(reply->per_gripper[t].grasps,
              static_cast<int>(in_process->per_tool[t].grasps.size()));
    EXPECT_EQ(reply->per_gripper[t].stop_reason, in_process->per_tool[t].stop_reason);
  }
}

TEST_F(ServerPlanTest, UnaryToolSetPlanReturnsTheStreamedRanking) {
  const auto streamed = client_->PlanGrasps(ToolSetRequest(), {});
  const auto unary = client_->Plan(ToolSetRequest());

  ASSERT_THAT(streamed, IsOk());
  ASSERT_THAT(unary, IsOk());
  EXPECT_EQ(unary->ranking, streamed->ranking);
  ASSERT_EQ(unary->result.grasps.size(), streamed->result.grasps.size());
  for (size_t i = 0; i < unary->result.grasps.size(); ++i) {
    EXPECT_EQ(unary->result.grasps[i].tool, streamed->result.grasps[i].tool);
    EXPECT_EQ(unary->result.grasps[i].rank, static_cast<int>(i));
  }
}

// Read as raw messages, so the client's own mapping of names to tools hides nothing.
TEST_F(ServerPlanTest, EveryStreamedGraspNamesItsGripper) {
  for (const bool tool_set : {false, true}) {
    v1::PlanRequest request;
    convert::ToProto(tool_set ? ToolSetRequest() : ShaftRequest(), &request);

    const testing::RawPlanStream raw = testing::StreamPlanRaw(server().address(), request);

    ASSERT_TRUE(raw.status.ok()) << raw.status.error_message();
    ASSERT_FALSE(raw.messages.empty());
    std::set<std::string> grippers;
    for (const v1::PlanGraspsResponse& m : raw.messages) {
      if (m.has_candidate()) grippers.insert(m.candidate().gripper());
    }
    const std::set<std::string> expected =
        tool_set ? std::set<std::string>{"flat_pad", "plate"} : std::set<std::string>{"default"};
    EXPECT_EQ(grippers, expected);
    const v1::PlanSummary& summary = raw.messages.back().summary();
    EXPECT_EQ(summary.gripper(), tool_set ? "flat_pad,plate" : "default");
    EXPECT_EQ(summary.per_gripper_size(), tool_set ? 2 : 0);
  }
}

TEST_F(ServerPlanTest, UnaryPlanReturnsTheStreamedGraspsRanked) {
  const auto streamed = client_->PlanGrasps(ShaftRequest(3), {});
  const auto unary = client_->Plan(ShaftRequest(3));

  ASSERT_THAT(streamed, IsOk());
  ASSERT_THAT(unary, IsOk());
  ASSERT_EQ(unary->result.grasps.size(), streamed->result.grasps.size());
  for (size_t i = 0; i < unary->result.grasps.size(); ++i) {
    EXPECT_EQ(unary->result.grasps[i].rank, static_cast<int>(i));
    EXPECT_EQ(unary->result.grasps[i].seed_index, streamed->result.grasps[i].seed_index);
  }
  EXPECT_EQ(unary->ranking, streamed->ranking);
}

// The planner checks the cancel flag between ISF batches (4 runs, a few ms): the server's own
// clock, from OnCancel to the planner's return, must stay within a batch or so. 0.5 s leaves room
// for a loaded 2-core CI machine and the sanitizer builds, and still fails a planner that ignores
// the flag (this plan would run for its 30 s budget).
constexpr double kCancelStopLimitS = 0.5;

TEST_F(ServerPlanTest, CancelMidStreamStopsTheIsfWork) {
  const auto before = server().ScrapeMetrics();
  ASSERT_THAT(before, IsOk());
  const double stops_before = testing::MetricValue(*before, "fitgrasp_cancel_stop_seconds_count");
  const double stop_s_before = testing::MetricValue(*before, "fitgrasp_cancel_stop_seconds_sum");
  const auto stream = client_->StartPlanGrasps(LongRequest(30.0));

  ASSERT_TRUE(stream->Next().has_value());
  stream->Cancel();
  const auto reply = stream->Finish();

  EXPECT_THAT(reply, StatusIs(absl::StatusCode::kCancelled));
  ASSERT_EQ(
      WaitForMetric(server(), "fitgrasp_cancel_stop_seconds_count", {}, stops_before + 1, 20.0),
      stops_before + 1)
      << server().Log();
  const auto after = server().ScrapeMetrics();
  ASSERT_THAT(after, IsOk());
  const double stop_s =
      testing::MetricValue(*after, "fitgrasp_cancel_stop_seconds_sum") - stop_s_before;
  RecordProperty("cancel_stop_us", static_cast<int>(stop_s * 1e6));
  EXPECT_LT(stop_s, kCancelStopLimitS) << "the planner ran on " << stop_s << " s after the cancel";
  EXPECT_EQ(WaitForMetric(server(), "fitgrasp_rpcs_in_flight", {}, 0.0, 20.0), 0.0);
  EXPECT_THAT(server().Log(), HasSubstr("stop cancelled"));
}

TEST_F(ServerPlanTest, DeadlineEndsTheStreamAndThePlan) {
  const auto before = server().ScrapeMetrics();
  ASSERT_THAT(before, IsOk());
  const double expired_before = testing::MetricValue(
      *before, "fitgrasp_rpcs_total", {{"method", "PlanGrasps"}, {"code", "DEADLINE_EXCEEDED"}});
  const Clock::time_point start = Clock::now();

  const auto reply = client_->PlanGrasps(LongRequest(30.0), {}, {.timeout_s = 0.5});

  EXPECT_THAT(reply, StatusIs(absl::StatusCode::kDeadlineExceeded));
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 5.0);
  EXPECT_EQ(WaitForMetric(server(), "fitgrasp_rpcs_total",
                          {{"method", "PlanGrasps"}, {"code", "DEADLINE_EXCEEDED"}},
                          expired_before + 1, 20.0),
            expired_before + 1)
      << server().Log();
  EXPECT_EQ(WaitForMetric(server(), "fitgrasp_rpcs_in_flight", {}, 0.0, 20.0), 0.0);
}

TEST_F(ServerPlanTest, MetricsCountPlansAndFirstCandidates) {
  ASSERT_THAT(client_->PlanGrasps(ShaftRequest(5), {}), IsOk());

  const auto text = server().ScrapeMetrics();

  ASSERT_THAT(text, IsOk());
  EXPECT_GE(testing::MetricValue(*text, "fitgrasp_rpcs_total",
                                 {{"method", "PlanGrasps"}, {"code", "OK"}}),
            1.0);
  EXPECT_GE(testing::MetricValue(*text, "fitgrasp_first_candidate_seconds_count"), 1.0);
  EXPECT_GE(testing::MetricValue(*text, "fitgrasp_plan_queue_wait_seconds_count"), 1.0);
  EXPECT_GE(testing::MetricValue(*text, "fitgrasp_plan_seconds_count"), 1.0);
  EXPECT_GE(testing::MetricValue(*text, "fitgrasp_isf_runs_total"), 1.0);
  EXPECT_THAT(*text, HasSubstr("fitgrasp_plan_queue_depth"));
}

// A server with one plan thread and two queue slots, flooded with long plans.
TEST(ServerBurstTest, BurstBeyondTheQueueIsRefusedAndTheServerRecovers) {
  auto server = testing::ServerProcess::Start({.concurrent_plans = 1, .queue_depth = 2});
  ASSERT_THAT(server, IsOk());
  const auto client = client::GraspClient::Create({.target = (*server)->address()});
  ASSERT_THAT(client, IsOk());
  constexpr int kCalls = 12;
  std::vector<absl::StatusCode> codes(kCalls, absl::StatusCode::kUnknown);
  std::atomic<int> ready{0};
  std::vector<std::thread> callers;

  for (int i = 0; i < kCalls; ++i) {
    callers.emplace_back([&, i] {
      const ServicePlanRequest request = LongRequest(1.0);
      ready.fetch_add(1);
      while (ready.load() < kCalls) std::this_thread::yield();
      codes[static_cast<size_t>(i)] = (*client)->Plan(request).status().code();
    });
  }
  for (std::thread& t : callers) t.join();

  const int ok = static_cast<int>(std::count(codes.begin(), codes.end(), absl::StatusCode::kOk));
  const int refused = static_cast<int>(
      std::count(codes.begin(), codes.end(), absl::StatusCode::kResourceExhausted));
  EXPECT_EQ(ok + refused, kCalls);
  EXPECT_GE(ok, 1);
  EXPECT_GE(refused, 1);
  const auto metrics = (*server)->ScrapeMetrics();
  ASSERT_THAT(metrics, IsOk());
  EXPECT_EQ(testing::MetricValue(*metrics, "fitgrasp_rpcs_total", {{"code", "RESOURCE_EXHAUSTED"}}),
            refused)
      << "a refused call was retried";
  EXPECT_EQ(
      testing::RunCommand(testing::HealthProbeBinary(), {"--address", (*server)->address(),
                                                         "--service", "fitgrasp.v1.GraspPlanner"})
          .exit_code,
      0);
  EXPECT_THAT((*client)->Plan(ShaftRequest()), IsOk());
  EXPECT_EQ((*server)->Stop(), 0) << (*server)->Log();
}

}  // namespace
}  // namespace fitgrasp
