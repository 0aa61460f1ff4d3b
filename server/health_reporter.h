#pragma once

#include <mutex>
#include <string>

#include <grpcpp/health_check_service_interface.h>

namespace fitgrasp::server {

/// The grpc.health.v1 statuses of the server (gRPC's default health service):
///   ""                        SERVING while the process runs (liveness)
///   "fitgrasp.v1.GraspPlanner" SERVING once at least one gripper is loaded (readiness)
/// and everything NOT_SERVING, for good, once the drain begins. Thread-safe.
class HealthReporter {
 public:
  static constexpr const char* kPlannerService = "fitgrasp.v1.GraspPlanner";

  /// Starts reporting through `health` (not owned; null = the server has none): "" SERVING,
  /// the planner NOT_SERVING until SetPlannerReady(true).
  void Attach(grpc::HealthCheckServiceInterface* health);
  void SetPlannerReady(bool ready);
  /// NOT_SERVING everywhere; later updates are ignored.
  void Drain();

 private:
  std::mutex mu_;  // Guards the members below (std::mutex: see ModelRegistry).
  grpc::HealthCheckServiceInterface* health_ = nullptr;
  bool ready_ = false;
  bool draining_ = false;
};

}  // namespace fitgrasp::server
