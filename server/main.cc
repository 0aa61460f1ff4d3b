// fitgrasp-server: the grasp planning service (docs/service.md).
//
//   fitgrasp-server [--config FILE.yaml] [--listen HOST:PORT] [--metrics-listen HOST:PORT]
//                   [--port-file FILE] [--log-level LEVEL]
//
// Exit codes: 0 after a clean drain (SIGTERM or SIGINT), 2 for a bad config or command line,
// 1 when the server cannot start (port in use, gripper folder errors).
#include <malloc.h>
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

// Keeps freed memory in the process for the next plan instead of handing it back to the kernel.
// Every plan allocates fresh buffers the size of its cloud (the request's bytes on a gRPC thread,
// the decoded doubles and the scene on a plan thread). With glibc's default, dynamic thresholds
// those pages went back to the kernel after each plan (trimmed arena tops, large blocks mapped
// afresh) and were faulted in again by the next one: about 1,470 page faults per 150k-point plan
// with normals, 16 with these settings (bench/service_benchmark, perf stat on the server). A
// fault costs about 10 us on the 2-core VM, so that was most of the 13 ms service overhead and
// of its spread. Blocks below kMmapThreshold now come from the arenas and are reused, and each
// arena keeps up to kTrimThreshold of free memory mapped: the resident size stays near the peak
// of the largest plans served so far.
void RetainFreedMemory() {
  constexpr int kMmapThreshold = 32 << 20;   // glibc's largest allowed value (64-bit).
  constexpr int kTrimThreshold = 256 << 20;  // Free memory an arena keeps before trimming.
  if (mallopt(M_MMAP_THRESHOLD, kMmapThreshold) != 1 ||
      mallopt(M_TRIM_THRESHOLD, kTrimThreshold) != 1) {
    std::fprintf(stderr, "fitgrasp-server: mallopt refused the memory thresholds\n");
  }
}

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
  RetainFreedMemory();  // Before any thread or large allocation exists.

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
