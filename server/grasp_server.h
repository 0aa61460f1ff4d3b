#pragma once

#include <memory>
#include <string>

#include "absl/status/statusor.h"
#include <grpcpp/server.h>

#include "core/common/thread_pool.h"
#include "server/call_info.h"
#include "server/grasp_planner_service.h"
#include "server/health_reporter.h"
#include "server/model_registry.h"
#include "server/plan_runner.h"
#include "server/server_config.h"
#include "server/service_context.h"
#include "server/service_metrics.h"

namespace fitgrasp::server {

/// The fitgrasp gRPC server: the planner service, grpc.health.v1, reflection, the Prometheus
/// endpoint, the plan and ISF pools and the model registry, wired from a ServerConfig.
///
/// Start order: metrics port, gRPC port (health NOT_SERVING for the planner), then the gripper
/// folder; the planner turns SERVING once a gripper is loaded. Drain() is the SIGTERM sequence.
/// Not thread-safe: one thread starts and drains it.
class GraspServer {
 public:
  /// Errors: kInvalidArgument (config), kUnavailable (a port cannot be bound), the gripper
  /// folder's errors (kNotFound, kInvalidArgument naming the file).
  static absl::StatusOr<std::unique_ptr<GraspServer>> Start(const ServerConfig& config);
  /// Drains if Drain was not called.
  ~GraspServer();
  GraspServer(const GraspServer&) = delete;
  GraspServer& operator=(const GraspServer&) = delete;

  int port() const { return port_; }
  int metrics_port() const { return metrics_->port(); }

  /// Health NOT_SERVING, waits drain.health_grace_s, Shutdown(now + drain.timeout_s) (calls
  /// still running then are cancelled and finish), joins the plan pool. Idempotent.
  void Drain();

 private:
  explicit GraspServer(const ServerConfig& config);

  ServerConfig config_;
  int port_ = 0;
  bool drained_ = false;
  // Destruction runs bottom-up: the gRPC server goes first, then the plan pool is joined (its
  // tasks still use everything above it), then the rest.
  std::unique_ptr<ServiceMetrics> metrics_;
  std::unique_ptr<ModelRegistry> models_;
  std::unique_ptr<ThreadPool> isf_pool_;
  std::unique_ptr<PlanRunner> runner_;
  HealthReporter health_;
  RequestIds request_ids_;
  ServiceContext context_;
  std::unique_ptr<GraspPlannerService> service_;
  std::unique_ptr<ThreadPool> plan_pool_;
  std::unique_ptr<grpc::Server> server_;
};

}  // namespace fitgrasp::server
