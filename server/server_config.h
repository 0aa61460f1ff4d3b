#pragma once

// fitgrasp-server's configuration: one YAML file (the shipped default is
// deploy/fitgrasp-server.yaml, every key documented there). Every key is optional and has the
// default written below; unknown keys are errors, so typos do not pass silently.

#include <cstdint>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

#include "proto/convert/service_types.h"

namespace fitgrasp::server {

/// Plans run on a fixed pool with a bounded queue (admission control): a plan that finds every
/// plan thread busy and the queue full is refused at once with RESOURCE_EXHAUSTED.
struct PoolOptions {
  int concurrent_plans = 2;  ///< Plan threads: plans that run at once, 1..256.
  int queue_depth = 8;       ///< Plans that may wait for a plan thread, 1..10000.
  /// Threads shared by the ISF runs of all plans; 0 = the number of cores.
  int isf_threads = 0;
};

/// What one request may ask for.
struct LimitOptions {
  int max_cloud_points = 2'000'000;  ///< Above a 1.3 MP sensor, with headroom.
  /// gRPC receive limit. Must hold max_cloud_points × 12 bytes (xyz); × 24 with normals.
  int64_t max_receive_message_bytes = 64ll << 20;
  int max_grasps = 1000;             ///< Largest PlanRequest.max_grasps.
  int max_isf_runs = 100'000;        ///< Largest overrides.max_isf_runs.
  double max_time_budget_s = 30.0;   ///< Largest overrides.time_budget_s.
  int max_registered_grippers = 32;  ///< Grippers RegisterGripper may add.
  /// Most grippers in one PlanRequest.tool_set, 1..64: the ten shipped ones. They plan one after
  /// another, so a tool set holds its plan thread up to this many time budgets.
  int max_tool_set = 10;
};

/// Planner settings of requests that do not set them (the rest are PlannerOptions' defaults).
struct PlannerDefaults {
  int max_grasps = 10;
  int max_isf_runs = 200;
  double time_budget_s = 2.0;
  uint64_t seed = 1;
  ExplorerChoice explorer = ExplorerChoice::kAuto;  ///< "baseline", "rcnn" or "auto".
};

/// Keepalive and connection ageing (gRPC channel arguments; SERVICE-NOTES §1 2.4). Clients must
/// ping no more often than min_client_ping_interval_ms (the fitgrasp client pings every 20 s).
struct KeepaliveOptions {
  int time_ms = 30'000;     ///< The server pings an idle connection this often.
  int timeout_ms = 10'000;  ///< ... and drops it when the ping is not answered in this time.
  int min_client_ping_interval_ms = 10'000;  ///< Client pings closer than this are strikes.
  int max_ping_strikes = 2;  ///< Strikes before GOAWAY too_many_pings (0 = unlimited).
  /// Connections are closed after this age (clients reconnect and re-resolve; 0 = never).
  int max_connection_age_ms = 600'000;
  /// Grace for calls on an aged connection; at least the longest plan.
  int max_connection_age_grace_ms = 60'000;
};

/// The SIGTERM sequence: health NOT_SERVING, wait health_grace_s (load balancers and probes see
/// it), Shutdown with timeout_s for the calls in flight (then they are cancelled), join the pools.
struct DrainOptions {
  double health_grace_s = 1.0;  ///< 0..600.
  double timeout_s = 30.0;      ///< 0..3600.
};

struct ServerConfig {
  /// host:port of the gRPC service; port 0 picks a free port (see --port-file).
  std::string listen = "127.0.0.1:50051";
  /// host:port of the Prometheus /metrics endpoint (loopback by default); empty = off.
  std::string metrics_listen = "127.0.0.1:9464";
  PoolOptions pool = {};
  LimitOptions limits = {};
  PlannerDefaults planner = {};
  /// Folder with one sub-folder per gripper holding its gripper.yaml (and meshes). A relative
  /// path is looked up beside the config file first, then among the bundled data (DataPath).
  std::string gripper_folder = "grippers";
  /// The gripper of requests that name none; empty = the only gripper when exactly one is loaded.
  std::string default_gripper = "default";
  /// The learned explorer's detector model (ONNX). This build has no detector: it must be empty.
  std::string detector_model;
  KeepaliveOptions keepalive = {};
  DrainOptions drain = {};
  std::string log_level = "info";  ///< trace, debug, info, warn, error, critical, off.
};

/// kInvalidArgument naming the bad key.
absl::Status Validate(const ServerConfig& config);

/// Parses the YAML text (`source` names it in errors: "source:line: key 'a.b': ..."), validates
/// it, and resolves a relative gripper_folder against `config_dir` (when it exists there).
absl::StatusOr<ServerConfig> ParseServerConfig(const std::string& yaml_text,
                                               const std::string& source,
                                               const std::string& config_dir);

/// Reads and parses `path`. kNotFound when it cannot be read.
absl::StatusOr<ServerConfig> LoadServerConfig(const std::string& path);

}  // namespace fitgrasp::server
