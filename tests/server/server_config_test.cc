#include "server/server_config.h"

#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/testing/status_matchers.h"
#include "tests/testing/synthetic.h"

namespace fitgrasp::server {
namespace {

using ::testing::HasSubstr;
using testing::IsOk;
using testing::StatusIs;

TEST(ServerConfigTest, EmptyFileGivesTheDocumentedDefaults) {
  const auto config = ParseServerConfig("", "empty.yaml", "/nonexistent");

  ASSERT_THAT(config, IsOk());
  EXPECT_EQ(config->listen, "127.0.0.1:50051");
  EXPECT_EQ(config->metrics_listen, "127.0.0.1:9464");
  EXPECT_EQ(config->pool.concurrent_plans, 2);
  EXPECT_EQ(config->planner.explorer, ExplorerChoice::kAuto);
  EXPECT_TRUE(std::filesystem::is_directory(config->gripper_folder)) << config->gripper_folder;
}

TEST(ServerConfigTest, ShippedConfigLoadsAndStatesTheDefaults) {
  const ServerConfig defaults;

  const auto shipped = LoadServerConfig(testing::SourcePath("deploy/fitgrasp-server.yaml"));

  ASSERT_THAT(shipped, IsOk());
  EXPECT_EQ(shipped->listen, defaults.listen);
  EXPECT_EQ(shipped->metrics_listen, defaults.metrics_listen);
  EXPECT_EQ(shipped->pool.queue_depth, defaults.pool.queue_depth);
  EXPECT_EQ(shipped->limits.max_cloud_points, defaults.limits.max_cloud_points);
  EXPECT_EQ(shipped->limits.max_receive_message_bytes, defaults.limits.max_receive_message_bytes);
  EXPECT_EQ(shipped->planner.time_budget_s, defaults.planner.time_budget_s);
  EXPECT_EQ(shipped->keepalive.min_client_ping_interval_ms,
            defaults.keepalive.min_client_ping_interval_ms);
  EXPECT_EQ(shipped->drain.timeout_s, defaults.drain.timeout_s);
  EXPECT_TRUE(std::filesystem::exists(shipped->gripper_folder + "/default/gripper.yaml"));
}

TEST(ServerConfigTest, ReadsEverySection) {
  const std::string yaml =
      "listen: 0.0.0.0:6000\nmetrics: {listen: ''}\npool: {concurrent_plans: 3, queue_depth: 5}\n"
      "limits: {max_cloud_points: 1000, max_tool_set: 3}\nplanner: {explorer: baseline, seed: 9}\n"
      "grippers: {folder: /tmp, default: ''}\nkeepalive: {time_ms: 5000}\n"
      "drain: {health_grace_s: 0}\nlogging: {level: warn}\n";

  const auto c = ParseServerConfig(yaml, "test.yaml", "/");

  ASSERT_THAT(c, IsOk());
  EXPECT_EQ(c->listen, "0.0.0.0:6000");
  EXPECT_TRUE(c->metrics_listen.empty());
  EXPECT_EQ(c->pool.queue_depth, 5);
  EXPECT_EQ(c->limits.max_cloud_points, 1000);
  EXPECT_EQ(c->limits.max_tool_set, 3);
  EXPECT_EQ(c->planner.explorer, ExplorerChoice::kBaseline);
  EXPECT_EQ(c->planner.seed, 9u);
  EXPECT_EQ(c->gripper_folder, "/tmp");
  EXPECT_EQ(c->keepalive.time_ms, 5000);
  EXPECT_EQ(c->log_level, "warn");
}

TEST(ServerConfigTest, UnknownKeyIsNamedWithItsLine) {
  const auto c =
      ParseServerConfig("pool:\n  concurrent_plans: 2\n  queue_deep: 3\n", "t.yaml", "/");

  EXPECT_THAT(c, StatusIs(absl::StatusCode::kInvalidArgument,
                          HasSubstr("t.yaml:3: key 'pool.queue_deep': unknown key")));
}

TEST(ServerConfigTest, WrongTypeIsNamed) {
  const auto c = ParseServerConfig("pool: {concurrent_plans: many}\n", "t.yaml", "/");

  EXPECT_THAT(c, StatusIs(absl::StatusCode::kInvalidArgument,
                          HasSubstr("'pool.concurrent_plans': 'many' is not a valid integer")));
}

TEST(ServerConfigTest, OutOfRangeValuesAreNamed) {
  EXPECT_THAT(ParseServerConfig("pool: {queue_depth: 0}", "t", "/"),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("pool.queue_depth")));
  EXPECT_THAT(ParseServerConfig("listen: nowhere", "t", "/"),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("'listen'")));
  EXPECT_THAT(
      ParseServerConfig("limits: {max_receive_message_bytes: 1000}", "t", "/"),
      StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("limits.max_receive_message_bytes")));
  EXPECT_THAT(ParseServerConfig("limits: {max_tool_set: 0}", "t", "/"),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("limits.max_tool_set")));
  EXPECT_THAT(ParseServerConfig("planner: {explorer: magic}", "t", "/"),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("planner.explorer")));
  EXPECT_THAT(ParseServerConfig("detector: {model: x.onnx}", "t", "/"),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("detector.model")));
  EXPECT_THAT(ParseServerConfig("logging: {level: loud}", "t", "/"),
              StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("logging.level")));
}

TEST(ServerConfigTest, YamlSyntaxErrorNamesTheLine) {
  const auto c = ParseServerConfig("pool:\n  queue_depth: [1,\n", "bad.yaml", "/");

  EXPECT_THAT(c, StatusIs(absl::StatusCode::kInvalidArgument, HasSubstr("bad.yaml:")));
}

TEST(ServerConfigTest, MissingFileIsNotFound) {
  EXPECT_THAT(LoadServerConfig("/nonexistent/server.yaml"),
              StatusIs(absl::StatusCode::kNotFound, HasSubstr("/nonexistent/server.yaml")));
}

}  // namespace
}  // namespace fitgrasp::server
