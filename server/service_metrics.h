#pragma once

#include <prometheus/counter.h>
#include <prometheus/exposer.h>
#include <prometheus/family.h>
#include <prometheus/gauge.h>
#include <prometheus/histogram.h>
#include <prometheus/registry.h>

#include <memory>
#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include <grpcpp/support/status_code_enum.h>

namespace fitgrasp::server {

/// The server's Prometheus metrics (prometheus-cpp), served as text on /metrics. Thread-safe.
///
///   fitgrasp_rpcs_total{method, code}          RPCs by final gRPC status code
///   fitgrasp_rpcs_in_flight                     plan and registration calls not yet finished
///   fitgrasp_plan_queue_depth                   plans waiting for a plan thread
///   fitgrasp_plan_queue_wait_seconds            arrival to the start of planning (histogram)
///   fitgrasp_plan_seconds                       arrival to the end of planning (histogram)
///   fitgrasp_first_candidate_seconds            arrival to the first grasp found (histogram)
///   fitgrasp_cancel_stop_seconds                cancel of a running call to its end (histogram)
///   fitgrasp_plans_total{stop_reason}           finished plans by why they stopped
///   fitgrasp_isf_runs_total                     ISF runs done by all plans
///   fitgrasp_candidates_total                   grasps found by all plans
class ServiceMetrics {
 public:
  /// Serves /metrics on `listen` (host:port, port 0 = any free port); empty = not served (the
  /// metrics are still kept). kUnavailable when the port cannot be bound.
  static absl::StatusOr<std::unique_ptr<ServiceMetrics>> Create(const std::string& listen);
  ~ServiceMetrics();
  ServiceMetrics(const ServiceMetrics&) = delete;
  ServiceMetrics& operator=(const ServiceMetrics&) = delete;

  /// The bound /metrics port, or 0 when not served.
  int port() const { return port_; }

  void RpcFinished(std::string_view method, grpc::StatusCode code);
  void AddInFlight(double delta);
  void SetQueueDepth(double depth);
  void ObserveQueueWait(double seconds);
  void ObservePlan(double seconds, const std::string& stop_reason, int isf_runs, int candidates);
  void ObserveFirstCandidate(double seconds);
  /// A running plan or registration was cancelled (client cancel, deadline, shutdown) and its work
  /// returned `seconds` later.
  void ObserveCancelStop(double seconds);

 private:
  ServiceMetrics();

  std::shared_ptr<prometheus::Registry> registry_;
  std::unique_ptr<prometheus::Exposer> exposer_;
  int port_ = 0;
  bool loopback_ = false;  // /metrics answers on 127.0.0.1:port_.
  prometheus::Family<prometheus::Counter>* rpcs_ = nullptr;
  prometheus::Family<prometheus::Counter>* plans_ = nullptr;
  prometheus::Gauge* in_flight_ = nullptr;
  prometheus::Gauge* queue_depth_ = nullptr;
  prometheus::Histogram* queue_wait_ = nullptr;
  prometheus::Histogram* plan_time_ = nullptr;
  prometheus::Histogram* first_candidate_ = nullptr;
  prometheus::Histogram* cancel_stop_ = nullptr;
  prometheus::Counter* isf_runs_ = nullptr;
  prometheus::Counter* candidates_ = nullptr;
};

/// "OK", "INVALID_ARGUMENT", ... (the canonical names).
std::string_view StatusCodeName(grpc::StatusCode code);

}  // namespace fitgrasp::server
