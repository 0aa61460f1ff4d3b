#pragma once

// The real fitgrasp-server binary as a child process on 127.0.0.1 with ephemeral ports, for
// integration tests and the service benchmark. Never any other address.

#include <sys/types.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include <grpcpp/grpcpp.h>
#include <gtest/gtest.h>

#include "core/geometry/point_cloud.h"
#include "fitgrasp/v1/grasp_planner_service.grpc.pb.h"

namespace fitgrasp::testing {

/// Settings of a test server's config file (the rest are the server's defaults).
struct TestServerConfig {
  int concurrent_plans = 2;
  int queue_depth = 4;
  int isf_threads = 2;
  int max_cloud_points = 300'000;
  std::string gripper_folder = "";  ///< Empty = the repository's grippers/ folder.
  bool no_grippers = false;         ///< Load none (gripper folder "").
  double health_grace_s = 0.2;
  double drain_timeout_s = 20.0;
  std::string log_level = "debug";
};

/// The YAML text of `config` (listen and metrics are given on the command line).
std::string TestConfigYaml(const TestServerConfig& config);

/// A running fitgrasp-server. The destructor stops it (SIGTERM, then SIGKILL after 60 s).
class ServerProcess {
 public:
  /// Writes the config into a fresh temporary folder and starts the binary with
  /// --listen 127.0.0.1:0 --metrics-listen 127.0.0.1:0 --port-file; waits for the port file and
  /// for the planner's health to read SERVING (unless the config loads no gripper).
  static absl::StatusOr<std::unique_ptr<ServerProcess>> Start(const TestServerConfig& config = {},
                                                              double timeout_s = 120.0);
  ~ServerProcess();
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  std::string address() const;  ///< "127.0.0.1:<port>".
  int port() const { return port_; }
  int metrics_port() const { return metrics_port_; }
  pid_t pid() const { return pid_; }

  /// Sends `signal` to the server.
  void Signal(int signal) const;
  /// Sends SIGTERM (unless already sent) and waits for the exit: the exit code, or 128 + the
  /// signal that killed it, or -1 when it did not exit within `timeout_s` (then it is killed).
  int Stop(double timeout_s = 120.0);
  /// Everything the server wrote to stderr so far.
  std::string Log() const;
  /// GET /metrics from the server's Prometheus endpoint.
  absl::StatusOr<std::string> ScrapeMetrics() const;

 private:
  ServerProcess() = default;
  std::string folder_;
  pid_t pid_ = -1;
  int port_ = 0;
  int metrics_port_ = 0;
  bool stopped_ = false;
};

/// A fixture with one fitgrasp-server (TestServerConfig defaults) for the whole test suite:
/// started in SetUpTestSuite, stopped in TearDownTestSuite, where a drain that does not exit 0
/// fails the suite with the server's log. SetUp fails each test of a suite whose server did not
/// start. Derive a suite's fixture from it; an overriding SetUp calls SharedServerTest::SetUp()
/// first and returns if HasFatalFailure(). Suites run one after another, each with its own server.
class SharedServerTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite();
  static void TearDownTestSuite();
  void SetUp() override;

  /// The suite's server; valid in a test (after SetUp).
  static ServerProcess& server() { return *server_; }

 private:
  static ServerProcess* server_;
};

/// The sum of the samples of metric `name` whose labels include all of `labels` (0 if none).
double MetricValue(const std::string& metrics_text, const std::string& name,
                   const std::map<std::string, std::string>& labels = {});

/// Runs `binary` with `args`, waits up to `timeout_s`; its exit code (-1 on timeout) and output.
struct CommandResult {
  int exit_code = -1;
  std::string output;  ///< stdout and stderr.
};
CommandResult RunCommand(const std::string& binary, const std::vector<std::string>& args,
                         double timeout_s = 60.0);

/// A streaming PlanGrasps to the server at `address`, read through gRPC's generated stub alone
/// (no client library maps names or checks the stream), within a 120 s deadline: every message in
/// order, and the call's status.
struct RawPlanStream {
  grpc::Status status;
  std::vector<v1::PlanGraspsResponse> messages;
  int candidates() const;  ///< How many messages are candidates.
};
RawPlanStream StreamPlanRaw(const std::string& address, const v1::PlanRequest& request);

/// The binaries built with the tests.
std::string ServerBinary();
std::string HealthProbeBinary();
std::string CliBinary();

/// The default gripper's YAML text and mesh bytes, as RegisterGripper takes them.
struct GripperFiles {
  std::string yaml;
  std::map<std::string, std::string> meshes;
};
GripperFiles DefaultGripperFiles();

}  // namespace fitgrasp::testing
