#include "server/service_metrics.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <exception>
#include <thread>

#include "absl/strings/str_cat.h"

namespace fitgrasp::server {
namespace {

// Seconds, from half a millisecond (queueing on an idle server) to a minute (long plans).
prometheus::Histogram::BucketBoundaries TimeBuckets() {
  return {0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1,
          0.25,   0.5,   1.0,    2.5,   5.0,  10.0,  30.0, 60.0};
}

// Connects to 127.0.0.1:port and hangs up at once; false when nothing listens there.
bool Poke(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return false;
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool connected = connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof(addr)) == 0;
  close(fd);
  return connected;
}

}  // namespace

std::string_view StatusCodeName(grpc::StatusCode code) {
  switch (code) {
    case grpc::StatusCode::OK:
      return "OK";
    case grpc::StatusCode::CANCELLED:
      return "CANCELLED";
    case grpc::StatusCode::UNKNOWN:
      return "UNKNOWN";
    case grpc::StatusCode::INVALID_ARGUMENT:
      return "INVALID_ARGUMENT";
    case grpc::StatusCode::DEADLINE_EXCEEDED:
      return "DEADLINE_EXCEEDED";
    case grpc::StatusCode::NOT_FOUND:
      return "NOT_FOUND";
    case grpc::StatusCode::ALREADY_EXISTS:
      return "ALREADY_EXISTS";
    case grpc::StatusCode::PERMISSION_DENIED:
      return "PERMISSION_DENIED";
    case grpc::StatusCode::RESOURCE_EXHAUSTED:
      return "RESOURCE_EXHAUSTED";
    case grpc::StatusCode::FAILED_PRECONDITION:
      return "FAILED_PRECONDITION";
    case grpc::StatusCode::ABORTED:
      return "ABORTED";
    case grpc::StatusCode::OUT_OF_RANGE:
      return "OUT_OF_RANGE";
    case grpc::StatusCode::UNIMPLEMENTED:
      return "UNIMPLEMENTED";
    case grpc::StatusCode::INTERNAL:
      return "INTERNAL";
    case grpc::StatusCode::UNAVAILABLE:
      return "UNAVAILABLE";
    case grpc::StatusCode::DATA_LOSS:
      return "DATA_LOSS";
    case grpc::StatusCode::UNAUTHENTICATED:
      return "UNAUTHENTICATED";
    default:
      return "UNKNOWN";
  }
}

ServiceMetrics::ServiceMetrics() : registry_(std::make_shared<prometheus::Registry>()) {
  rpcs_ = &prometheus::BuildCounter()
               .Name("fitgrasp_rpcs_total")
               .Help("RPCs by method and final gRPC status code")
               .Register(*registry_);
  plans_ = &prometheus::BuildCounter()
                .Name("fitgrasp_plans_total")
                .Help("Finished plans by the reason planning stopped")
                .Register(*registry_);
  in_flight_ = &prometheus::BuildGauge()
                    .Name("fitgrasp_rpcs_in_flight")
                    .Help("Plan and registration calls admitted and not yet finished")
                    .Register(*registry_)
                    .Add({});
  queue_depth_ = &prometheus::BuildGauge()
                      .Name("fitgrasp_plan_queue_depth")
                      .Help("Plans waiting for a plan thread")
                      .Register(*registry_)
                      .Add({});
  queue_wait_ = &prometheus::BuildHistogram()
                     .Name("fitgrasp_plan_queue_wait_seconds")
                     .Help("From the request's arrival to the start of planning")
                     .Register(*registry_)
                     .Add({}, TimeBuckets());
  plan_time_ = &prometheus::BuildHistogram()
                    .Name("fitgrasp_plan_seconds")
                    .Help("From the request's arrival to the end of planning")
                    .Register(*registry_)
                    .Add({}, TimeBuckets());
  first_candidate_ = &prometheus::BuildHistogram()
                          .Name("fitgrasp_first_candidate_seconds")
                          .Help("From the request's arrival to the first grasp found")
                          .Register(*registry_)
                          .Add({}, TimeBuckets());
  cancel_stop_ =
      &prometheus::BuildHistogram()
           .Name("fitgrasp_cancel_stop_seconds")
           .Help("From the cancel of a running plan (or registration) to the end of its work")
           .Register(*registry_)
           .Add({}, TimeBuckets());
  isf_runs_ = &prometheus::BuildCounter()
                   .Name("fitgrasp_isf_runs_total")
                   .Help("ISF runs done by all plans")
                   .Register(*registry_)
                   .Add({});
  candidates_ = &prometheus::BuildCounter()
                     .Name("fitgrasp_candidates_total")
                     .Help("Grasps found by all plans")
                     .Register(*registry_)
                     .Add({});
}

ServiceMetrics::~ServiceMetrics() {
  if (exposer_ == nullptr) return;
  // civetweb's listener thread polls its socket with a 2 s timeout and only then sees the stop
  // flag, so stopping it takes up to 2 s. A connection wakes it up at once: knock on the port
  // until the exposer is gone (loopback only; a listener bound elsewhere just stops slowly).
  std::atomic<bool> stopped{false};
  std::thread knocker([this, &stopped] {
    while (!stopped.load() && (!loopback_ || Poke(port_))) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  });
  exposer_.reset();
  stopped.store(true);
  knocker.join();
}

absl::StatusOr<std::unique_ptr<ServiceMetrics>> ServiceMetrics::Create(const std::string& listen) {
  std::unique_ptr<ServiceMetrics> metrics(new ServiceMetrics());
  if (listen.empty()) return metrics;
  try {
    metrics->exposer_ = std::make_unique<prometheus::Exposer>(listen, /*num_threads=*/1);
  } catch (const std::exception& e) {
    return absl::UnavailableError(
        absl::StrCat("cannot serve metrics on '", listen, "' (metrics.listen): ", e.what()));
  }
  metrics->exposer_->RegisterCollectable(metrics->registry_);
  const std::vector<int> ports = metrics->exposer_->GetListeningPorts();
  metrics->port_ = ports.empty() ? 0 : ports.front();
  const std::string host = listen.substr(0, listen.rfind(':'));
  metrics->loopback_ = host == "127.0.0.1" || host == "0.0.0.0" || host == "localhost";
  return metrics;
}

void ServiceMetrics::RpcFinished(std::string_view method, grpc::StatusCode code) {
  rpcs_->Add({{"method", std::string(method)}, {"code", std::string(StatusCodeName(code))}})
      .Increment();
}

void ServiceMetrics::AddInFlight(double delta) {
  if (delta >= 0) {
    in_flight_->Increment(delta);
  } else {
    in_flight_->Decrement(-delta);
  }
}

void ServiceMetrics::SetQueueDepth(double depth) { queue_depth_->Set(depth); }

void ServiceMetrics::ObserveQueueWait(double seconds) { queue_wait_->Observe(seconds); }

void ServiceMetrics::ObservePlan(double seconds, const std::string& stop_reason, int isf_runs,
                                 int candidates) {
  plan_time_->Observe(seconds);
  plans_->Add({{"stop_reason", stop_reason}}).Increment();
  isf_runs_->Increment(isf_runs);
  candidates_->Increment(candidates);
}

void ServiceMetrics::ObserveFirstCandidate(double seconds) { first_candidate_->Observe(seconds); }

void ServiceMetrics::ObserveCancelStop(double seconds) { cancel_stop_->Observe(seconds); }

}  // namespace fitgrasp::server
