#include "client/grasp_client.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "absl/strings/str_split.h"
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/geometry/cloud_io.h"
#include "tests/server/server_process.h"
#include "tests/testing/status_matchers.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp::client {
namespace {

using ::testing::HasSubstr;
using testing::IsOk;
using testing::StatusIs;

ServicePlanRequest ShaftRequest(int max_grasps = 3) {
  ServicePlanRequest request;
  request.cloud = testing::ShaftOnTable();
  request.seed = 7;
  request.max_grasps = max_grasps;
  request.overrides.max_isf_runs = 120;
  request.overrides.time_budget_s = 30.0;
  return request;
}

// Same keys and values, numbers within 1e-9 (rotations pass through quaternions on the wire).
void ExpectJsonNear(const nlohmann::json& a, const nlohmann::json& b, const std::string& where) {
  if (a.is_number() && b.is_number()) {
    EXPECT_NEAR(a.get<double>(), b.get<double>(), 1e-9) << where;
  } else if (a.is_object() && b.is_object()) {
    EXPECT_EQ(a.size(), b.size()) << where;
    for (const auto& [key, value] : a.items()) {
      if (b.contains(key)) ExpectJsonNear(value, b[key], where + "." + key);
    }
  } else if (a.is_array() && b.is_array() && a.size() == b.size()) {
    for (size_t i = 0; i < a.size(); ++i) ExpectJsonNear(a[i], b[i], where + "[]");
  } else {
    EXPECT_EQ(a, b) << where;
  }
}

// A loopback port with nothing listening (bound, then closed).
int ClosedPort() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr));
  socklen_t length = sizeof(addr);
  getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &length);
  close(fd);
  return ntohs(addr.sin_port);
}

TEST(GraspClientTest, OptionsAreValidated) {
  EXPECT_THAT(GraspClient::Create({.target = ""}), StatusIs(absl::StatusCode::kInvalidArgument));
  EXPECT_THAT(GraspClient::Create({.timeout_s = 0.0}),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("timeout_s")));
  EXPECT_THAT(GraspClient::Create({.keepalive_time_ms = 1000}),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("minimum ping interval")));
  EXPECT_THAT(GraspClient::Create({.max_attempts = 9}),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("max_attempts")));
  EXPECT_THAT(GraspClient::Create(), IsOk());
}

TEST(GraspClientTest, RetriesOnlyUnavailable) {
  const nlohmann::json config =
      nlohmann::json::parse(GraspClient::ServiceConfigJson({.max_attempts = 4}));

  const nlohmann::json& retry = config["methodConfig"][0]["retryPolicy"];

  EXPECT_EQ(retry["maxAttempts"], 4);
  EXPECT_EQ(retry["retryableStatusCodes"], nlohmann::json::array({"UNAVAILABLE"}));
  EXPECT_EQ(config["methodConfig"][0]["name"][0]["service"], "fitgrasp.v1.GraspPlanner");
}

TEST(GraspClientTest, UnreachableServerIsUnavailable) {
  const auto client = GraspClient::Create({.target = "127.0.0.1:" + std::to_string(ClosedPort()),
                                           .timeout_s = 10.0,
                                           .initial_backoff_s = 0.01,
                                           .max_backoff_s = 0.02});
  ASSERT_THAT(client, IsOk());
  const auto start = std::chrono::steady_clock::now();

  const auto info = (*client)->GetServerInfo();

  EXPECT_THAT(info, StatusIs(absl::StatusCode::kUnavailable));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 9.0);
}

class GraspClientServerTest : public testing::SharedServerTest {
 protected:
  void SetUp() override {
    SharedServerTest::SetUp();
    if (HasFatalFailure()) return;
    auto created = GraspClient::Create({.target = server().address()});
    ASSERT_THAT(created, IsOk());
    client_ = *std::move(created);
  }

  std::unique_ptr<GraspClient> client_;
};

TEST_F(GraspClientServerTest, IteratorReadsEveryGraspThenTheRankedReply) {
  const auto stream = client_->StartPlanGrasps(ShaftRequest(), {.request_id = "client-test-1"});
  std::vector<GraspCandidate> found;

  while (const auto grasp = stream->Next()) found.push_back(*grasp);
  const auto reply = stream->Finish();

  ASSERT_THAT(reply, IsOk());
  EXPECT_EQ(reply->request_id, "client-test-1");
  EXPECT_EQ(stream->request_id(), "client-test-1");
  ASSERT_EQ(found.size(), reply->result.grasps.size());
  for (const GraspCandidate& g : found) EXPECT_EQ(g.rank, -1);
  for (size_t i = 0; i < reply->ranking.size(); ++i) {
    const size_t index = static_cast<size_t>(reply->ranking[i]);
    EXPECT_EQ(reply->result.grasps[i].seed_index, found[index].seed_index);
  }
  EXPECT_THAT(stream->Finish(), StatusIs(absl::StatusCode::kFailedPrecondition));
}

TEST_F(GraspClientServerTest, AbandonedStreamIsCancelled) {
  ServicePlanRequest request = ShaftRequest(1000);
  request.overrides.max_isf_runs = 100'000;
  {
    const auto stream = client_->StartPlanGrasps(request);
    ASSERT_TRUE(stream->Next().has_value());
  }

  EXPECT_THAT(client_->Plan(ShaftRequest(1)), IsOk());
  const auto metrics = server().ScrapeMetrics();
  ASSERT_THAT(metrics, IsOk());
  EXPECT_GE(testing::MetricValue(*metrics, "fitgrasp_rpcs_total",
                                 {{"method", "PlanGrasps"}, {"code", "CANCELLED"}}),
            1.0);
}

TEST_F(GraspClientServerTest, ServerErrorsKeepTheirCodeAndMessage) {
  ServicePlanRequest request = ShaftRequest();
  request.gripper = "no_such_gripper";

  EXPECT_THAT(client_->Plan(request), StatusIs(absl::StatusCode::kNotFound,
                                               HasSubstr("unknown gripper 'no_such_gripper'")));
  EXPECT_THAT(client_->PlanGrasps(request, {}),
              StatusIs(absl::StatusCode::kNotFound, HasSubstr("no_such_gripper")));
}

TEST_F(GraspClientServerTest, ListsTheServersGrippers) {
  const auto grippers = client_->ListGrippers();

  ASSERT_THAT(grippers, IsOk());
  ASSERT_EQ(grippers->size(), 10u);  // The ten shipped grippers, by name: bar, bore, default, ...
  EXPECT_EQ((*grippers)[2].name, "default");
  EXPECT_NEAR((*grippers)[2].min_width, 0.010, 1e-12);
}

// `fitgrasp plan --json --quiet ARGS` on `cloud`, in-process and through `server`.
struct CliRuns {
  testing::CommandResult local;
  testing::CommandResult remote;
};

CliRuns RunCliBothWays(const PointCloud& cloud, const std::vector<std::string>& args,
                       const std::string& server) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("fitgrasp-cli-" + std::to_string(getpid()) + ".pcd"))
                               .string();
  EXPECT_THAT(SavePointCloudPcd(path, cloud), IsOk());
  std::vector<std::string> local = {"plan", "--cloud", path, "--json", "--quiet"};
  local.insert(local.end(), args.begin(), args.end());
  std::vector<std::string> remote = local;
  remote.insert(remote.end(), {"--server", server});
  CliRuns runs{testing::RunCommand(testing::CliBinary(), local, 120.0),
               testing::RunCommand(testing::CliBinary(), remote, 120.0)};
  std::filesystem::remove(path);
  return runs;
}

// The same grasp lines, timings aside; the two summaries (the last lines), parsed.
std::pair<nlohmann::json, nlohmann::json> ExpectSameGraspLines(const CliRuns& runs) {
  const std::vector<std::string> a = absl::StrSplit(runs.local.output, '\n', absl::SkipEmpty());
  const std::vector<std::string> b = absl::StrSplit(runs.remote.output, '\n', absl::SkipEmpty());
  EXPECT_EQ(a.size(), b.size()) << runs.local.output << "\n---\n" << runs.remote.output;
  if (a.size() != b.size() || a.size() < 2) return {};
  for (size_t i = 0; i + 1 < a.size(); ++i) {
    nlohmann::json x = nlohmann::json::parse(a[i]);
    nlohmann::json y = nlohmann::json::parse(b[i]);
    x.erase("found_after_ms");
    y.erase("found_after_ms");
    ExpectJsonNear(x, y, "grasp " + std::to_string(i));
  }
  return {nlohmann::json::parse(a.back())["summary"], nlohmann::json::parse(b.back())["summary"]};
}

// `fitgrasp plan --server` prints what the in-process `fitgrasp plan` prints, timings aside.
TEST_F(GraspClientServerTest, CliPlansThroughTheServerWithTheSameOutput) {
  const CliRuns runs = RunCliBothWays(
      testing::ShaftOnTable(),
      {"--seed", "5", "--max-grasps", "4", "--max-isf-runs", "80", "--time-budget", "30"},
      server().address());

  ASSERT_EQ(runs.local.exit_code, 0) << runs.local.output;
  ASSERT_EQ(runs.remote.exit_code, 0) << runs.remote.output;
  const auto [x, y] = ExpectSameGraspLines(runs);
  ASSERT_TRUE(x.is_object()) << runs.local.output;
  for (const char* key : {"grasps", "tilted_grasps", "explorer", "isf_runs", "duplicates",
                          "rejections", "stop_reason", "input_points", "scene_points"}) {
    EXPECT_EQ(x[key], y[key]) << key;
  }
}

// Several --gripper with --server: the server's tool set, each grasp line naming its gripper and
// the summary each gripper's plan, as the in-process tool set prints them.
TEST_F(GraspClientServerTest, CliPlansAToolSetThroughTheServerWithTheSameOutput) {
  const CliRuns runs = RunCliBothWays(testing::FlatBarOnTable(),
                                      {"--gripper", "flat_pad,plate", "--seed", "4", "--max-grasps",
                                       "8", "--max-isf-runs", "80", "--time-budget", "30"},
                                      server().address());

  ASSERT_EQ(runs.local.exit_code, 0) << runs.local.output;
  ASSERT_EQ(runs.remote.exit_code, 0) << runs.remote.output;
  const auto [x, y] = ExpectSameGraspLines(runs);
  ASSERT_TRUE(x.is_object()) << runs.local.output;
  EXPECT_THAT(runs.remote.output, HasSubstr(R"("gripper":"plate")"));
  for (const char* key : {"grasps", "tilted_grasps", "explorer", "isf_runs", "duplicates",
                          "rejections", "stop_reason", "input_points", "scene_points"}) {
    EXPECT_EQ(x[key], y[key]) << key;
  }
  ASSERT_EQ(y["per_gripper"].size(), 2u) << runs.remote.output;
  for (size_t t = 0; t < 2; ++t) {
    for (const char* key : {"gripper", "grasps", "kept", "isf_runs", "stop_reason"}) {
      EXPECT_EQ(x["per_gripper"][t][key], y["per_gripper"][t][key]) << t << "." << key;
    }
  }
}

TEST_F(GraspClientServerTest, CliReportsServerErrors) {
  const auto run = testing::RunCommand(
      testing::CliBinary(),
      {"plan", "--cloud", "/nonexistent/cloud.pcd", "--server", server().address()}, 60.0);

  EXPECT_NE(run.exit_code, 0);
  EXPECT_THAT(run.output, HasSubstr("/nonexistent/cloud.pcd"));
}

}  // namespace
}  // namespace fitgrasp::client
