// fitgrasp-server: the grasp planning service (docs/service.md).
//
//   fitgrasp-server [--config FILE.yaml] [--listen HOST:PORT] [--metrics-listen HOST:PORT]
//                   [--port-file FILE] [--log-level LEVEL]
//
// Exit codes: 0 after a clean drain (SIGTERM or SIGINT), 2 for a bad config or command line,
// 1 when the server cannot start (port in use, gripper folder errors).
#include <pthread.h>
#include <signal.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <CLI/CLI.hpp>

#include "core/common/data_path.h"
#include "server/grasp_server.h"
#include "server/server_config.h"

namespace {

// Writes "grpc_port=N\nmetrics_port=M\n" to `path` atomically (a reader never sees half).
bool WritePortFile(const std::string& path, int port, int metrics_port) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << "grpc_port=" << port << "\nmetrics_port=" << metrics_port << "\n";
    if (!out) return false;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  return !ec;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fitgrasp-server: grasp planning for customized parallel-jaw grippers over gRPC"};
  std::string config_path = fitgrasp::DataPath("deploy/fitgrasp-server.yaml");
  std::string listen;
  std::string metrics_listen;
  std::string port_file;
  std::string log_level;
  app.add_option("--config", config_path, "Server config (YAML)")->capture_default_str();
  app.add_option("--listen", listen, "gRPC host:port, overrides the config (port 0 = any)");
  app.add_option("--metrics-listen", metrics_listen,
                 "Prometheus host:port, overrides the config ('off' = none)");
  app.add_option("--port-file", port_file,
                 "Write the bound ports (grpc_port=N, metrics_port=M) here once serving");
  app.add_option("--log-level", log_level, "Overrides logging.level");
  CLI11_PARSE(app, argc, argv);

  // SIGTERM and SIGINT are blocked in every thread (all are created after this line) and taken
  // by the main thread with sigwait: nothing runs in signal context, and the drain runs here.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  auto config = fitgrasp::server::LoadServerConfig(config_path);
  if (!config.ok()) {
    std::fprintf(stderr, "fitgrasp-server: %s\n", std::string(config.status().message()).c_str());
    return 2;
  }
  if (!listen.empty()) config->listen = listen;
  if (metrics_listen == "off") {
    config->metrics_listen.clear();
  } else if (!metrics_listen.empty()) {
    config->metrics_listen = metrics_listen;
  }
  if (!log_level.empty()) config->log_level = log_level;
  if (absl::Status valid = fitgrasp::server::Validate(*config); !valid.ok()) {
    std::fprintf(stderr, "fitgrasp-server: %s\n", std::string(valid.message()).c_str());
    return 2;
  }
  auto logger = spdlog::stderr_color_mt("fitgrasp-server");
  logger->set_pattern("%Y-%m-%dT%H:%M:%S.%e %^%l%$ %v");
  logger->set_level(spdlog::level::from_str(config->log_level));
  logger->flush_on(spdlog::level::info);
  spdlog::set_default_logger(logger);
  spdlog::info("config {}", config_path);

  auto server = fitgrasp::server::GraspServer::Start(*config);
  if (!server.ok()) {
    spdlog::error("cannot start: {}", server.status().ToString());
    return 1;
  }
  if (!port_file.empty() &&
      !WritePortFile(port_file, (*server)->port(), (*server)->metrics_port())) {
    spdlog::error("cannot write the port file '{}'", port_file);
    return 1;
  }
  int received = 0;
  sigwait(&signals, &received);
  spdlog::info("received {}", received == SIGTERM ? "SIGTERM" : "SIGINT");
  (*server)->Drain();
  server->reset();
  spdlog::info("stopped");
  spdlog::shutdown();
  return 0;
}
