#include "tests/server/server_process.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "absl/strings/match.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "grpc/health/v1/health.grpc.pb.h"
#include <grpcpp/grpcpp.h>

#include "core/geometry/mesh_io.h"
#include "core/gripper/gripper_yaml.h"
#include "tests/testing/synthetic.h"

extern char** environ;

namespace fitgrasp::testing {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Spawns `binary args...` with stdout and stderr to `log_path`.
absl::StatusOr<pid_t> Spawn(const std::string& binary, const std::vector<std::string>& args,
                            const std::string& log_path) {
  std::vector<std::string> storage = {binary};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, binary.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return absl::InternalError(absl::StrCat("cannot start ", binary, ": errno ", rc));
  return pid;
}

// Waits for `pid` up to `timeout_s`: its exit code (128 + signal when killed), or -1.
int WaitFor(pid_t pid, double timeout_s) {
  const Clock::time_point end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                   std::chrono::duration<double>(timeout_s));
  while (true) {
    int status = 0;
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) {
      if (WIFEXITED(status)) return WEXITSTATUS(status);
      if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
      return -1;
    }
    if (r < 0 || Clock::now() >= end) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

std::map<std::string, std::string> ParseKeyValues(const std::string& text) {
  std::map<std::string, std::string> out;
  for (const absl::string_view line : absl::StrSplit(text, '\n', absl::SkipEmpty())) {
    const std::vector<std::string> kv = absl::StrSplit(line, absl::MaxSplits('=', 1));
    if (kv.size() == 2) out[kv[0]] = kv[1];
  }
  return out;
}

bool WaitForPlannerServing(const std::string& address, double timeout_s) {
  const auto channel = grpc::CreateChannel(address, grpc::InsecureChannelCredentials());
  const auto stub = grpc::health::v1::Health::NewStub(channel);
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() +
                       std::chrono::duration_cast<std::chrono::system_clock::duration>(
                           std::chrono::duration<double>(timeout_s)));
  grpc::health::v1::HealthCheckRequest request;
  request.set_service("fitgrasp.v1.GraspPlanner");
  const auto reader = stub->Watch(&context, request);
  grpc::health::v1::HealthCheckResponse response;
  while (reader->Read(&response)) {
    if (response.status() == grpc::health::v1::HealthCheckResponse::SERVING) {
      context.TryCancel();
      while (reader->Read(&response)) {
      }
      (void)reader->Finish();
      return true;
    }
  }
  (void)reader->Finish();
  return false;
}

}  // namespace

std::string TestConfigYaml(const TestServerConfig& c) {
  const std::string folder =
      c.no_grippers ? "" : (c.gripper_folder.empty() ? SourcePath("grippers") : c.gripper_folder);
  return absl::StrCat(
      "pool:\n  concurrent_plans: ", c.concurrent_plans, "\n  queue_depth: ", c.queue_depth,
      "\n  isf_threads: ", c.isf_threads, "\nlimits:\n  max_cloud_points: ", c.max_cloud_points,
      "\n  max_time_budget_s: 60\n  max_registered_grippers: 4", "\ngrippers:\n  folder: \"",
      folder, "\"\n  default: default", "\ndrain:\n  health_grace_s: ", c.health_grace_s,
      "\n  timeout_s: ", c.drain_timeout_s, "\nlogging:\n  level: ", c.log_level, "\n");
}

absl::StatusOr<std::unique_ptr<ServerProcess>> ServerProcess::Start(const TestServerConfig& config,
                                                                    double timeout_s) {
  std::string folder = (fs::temp_directory_path() / "fitgrasp-server-test-XXXXXX").string();
  if (mkdtemp(folder.data()) == nullptr) return absl::InternalError("mkdtemp failed");
  std::unique_ptr<ServerProcess> server(new ServerProcess());
  server->folder_ = folder;
  const std::string config_path = folder + "/server.yaml";
  const std::string port_path = folder + "/ports";
  std::ofstream(config_path) << TestConfigYaml(config);
  auto pid = Spawn(ServerBinary(),
                   {"--config", config_path, "--listen", "127.0.0.1:0", "--metrics-listen",
                    "127.0.0.1:0", "--port-file", port_path},
                   folder + "/server.log");
  if (!pid.ok()) return pid.status();
  server->pid_ = *pid;
  const Clock::time_point end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                   std::chrono::duration<double>(timeout_s));
  std::error_code ec;
  while (!fs::exists(port_path, ec)) {
    int status = 0;
    if (waitpid(server->pid_, &status, WNOHANG) == server->pid_) {
      server->stopped_ = true;
      return absl::InternalError(absl::StrCat("fitgrasp-server exited: ", server->Log()));
    }
    if (Clock::now() >= end) {
      return absl::DeadlineExceededError(absl::StrCat("no port file: ", server->Log()));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const auto ports = ParseKeyValues(ReadAll(port_path));
  if (!absl::SimpleAtoi(ports.count("grpc_port") ? ports.at("grpc_port") : "", &server->port_) ||
      !absl::SimpleAtoi(ports.count("metrics_port") ? ports.at("metrics_port") : "",
                        &server->metrics_port_)) {
    return absl::InternalError(absl::StrCat("bad port file: ", ReadAll(port_path)));
  }
  if (!config.no_grippers && !WaitForPlannerServing(server->address(), timeout_s)) {
    return absl::DeadlineExceededError(absl::StrCat("planner never SERVING: ", server->Log()));
  }
  return server;
}

ServerProcess::~ServerProcess() {
  if (pid_ > 0 && !stopped_) Stop(60.0);
  std::error_code ec;
  if (!folder_.empty()) fs::remove_all(folder_, ec);
}

std::string ServerProcess::address() const { return absl::StrCat("127.0.0.1:", port_); }

void ServerProcess::Signal(int signal) const {
  if (pid_ > 0 && !stopped_) kill(pid_, signal);
}

int ServerProcess::Stop(double timeout_s) {
  if (stopped_) return -1;
  kill(pid_, SIGTERM);
  const int code = WaitFor(pid_, timeout_s);
  if (code == -1) {
    kill(pid_, SIGKILL);
    WaitFor(pid_, 10.0);
  }
  stopped_ = true;
  return code;
}

ServerProcess* SharedServerTest::server_ = nullptr;

void SharedServerTest::SetUpTestSuite() {
  auto started = ServerProcess::Start();
  ASSERT_TRUE(started.ok()) << started.status();
  server_ = started->release();
}

void SharedServerTest::TearDownTestSuite() {
  if (server_ != nullptr) {
    EXPECT_EQ(server_->Stop(), 0) << server_->Log();
  }
  delete server_;
  server_ = nullptr;
}

void SharedServerTest::SetUp() { ASSERT_NE(server_, nullptr) << "fitgrasp-server did not start"; }

std::string ServerProcess::Log() const { return ReadAll(folder_ + "/server.log"); }

absl::StatusOr<std::string> ServerProcess::ScrapeMetrics() const {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return absl::InternalError("socket failed");
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(metrics_port_));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)) != 0) {
    close(fd);
    return absl::UnavailableError("cannot connect to the metrics port");
  }
  const std::string request = "GET /metrics HTTP/1.0\r\nHost: 127.0.0.1\r\n\r\n";
  if (write(fd, request.data(), request.size()) != static_cast<ssize_t>(request.size())) {
    close(fd);
    return absl::UnavailableError("cannot send the metrics request");
  }
  std::string response;
  char buffer[8192];
  for (ssize_t n = read(fd, buffer, sizeof(buffer)); n > 0; n = read(fd, buffer, sizeof(buffer))) {
    response.append(buffer, static_cast<size_t>(n));
  }
  close(fd);
  const size_t body = response.find("\r\n\r\n");
  if (body == std::string::npos) return absl::InternalError("malformed metrics response");
  return response.substr(body + 4);
}

double MetricValue(const std::string& text, const std::string& name,
                   const std::map<std::string, std::string>& labels) {
  double sum = 0.0;
  for (const absl::string_view line : absl::StrSplit(text, '\n', absl::SkipEmpty())) {
    if (line.front() == '#' || !absl::StartsWith(line, name)) continue;
    const absl::string_view rest = line.substr(name.size());
    if (!rest.empty() && rest.front() != '{' && rest.front() != ' ') continue;  // A longer name.
    bool match = true;
    for (const auto& [key, value] : labels) {
      if (rest.find(absl::StrCat(key, "=\"", value, "\"")) == absl::string_view::npos) {
        match = false;
      }
    }
    double v = 0.0;
    const size_t space = rest.rfind(' ');
    if (match && space != absl::string_view::npos && absl::SimpleAtod(rest.substr(space + 1), &v)) {
      sum += v;
    }
  }
  return sum;
}

CommandResult RunCommand(const std::string& binary, const std::vector<std::string>& args,
                         double timeout_s) {
  std::string folder = (fs::temp_directory_path() / "fitgrasp-command-XXXXXX").string();
  CommandResult result;
  if (mkdtemp(folder.data()) == nullptr) return result;
  const std::string log = folder + "/output";
  auto pid = Spawn(binary, args, log);
  if (pid.ok()) {
    result.exit_code = WaitFor(*pid, timeout_s);
    if (result.exit_code == -1) {
      kill(*pid, SIGKILL);
      WaitFor(*pid, 10.0);
    }
  }
  result.output = ReadAll(log);
  std::error_code ec;
  fs::remove_all(folder, ec);
  return result;
}

std::string ServerBinary() { return FITGRASP_SERVER_BINARY; }
std::string HealthProbeBinary() { return FITGRASP_HEALTH_BINARY; }
std::string CliBinary() { return FITGRASP_CLI_BINARY; }

int RawPlanStream::candidates() const {
  return static_cast<int>(
      std::count_if(messages.begin(), messages.end(),
                    [](const v1::PlanGraspsResponse& m) { return m.has_candidate(); }));
}

RawPlanStream StreamPlanRaw(const std::string& address, const v1::PlanRequest& request) {
  const auto stub =
      v1::GraspPlanner::NewStub(grpc::CreateChannel(address, grpc::InsecureChannelCredentials()));
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(120));
  const auto reader = stub->PlanGrasps(&context, request);
  RawPlanStream out;
  v1::PlanGraspsResponse message;
  while (reader->Read(&message)) out.messages.push_back(message);
  out.status = reader->Finish();
  return out;
}

GripperFiles DefaultGripperFiles() {
  GripperFiles files;
  const fs::path yaml_path = SourcePath("grippers/default/gripper.yaml");
  files.yaml = ReadAll(yaml_path.string());
  const MeshResolver record = [&](const std::string& path,
                                  double scale) -> absl::StatusOr<TriangleMesh> {
    const fs::path file = yaml_path.parent_path() / path;
    files.meshes[path] = ReadAll(file.string());
    return LoadMesh(file.string(), scale);
  };
  const auto spec = ParseGripperYaml(files.yaml, yaml_path.string(), record);
  if (!spec.ok()) std::fprintf(stderr, "default gripper: %s\n", spec.status().ToString().c_str());
  return files;
}

}  // namespace fitgrasp::testing
