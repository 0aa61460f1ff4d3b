// fitgrasp-health: a grpc.health.v1 probe for Docker HEALTHCHECK and Kubernetes exec probes.
//
//   fitgrasp-health --address HOST:PORT [--service NAME] [--timeout-ms MS]
//
// Exits 0 only when the service answers SERVING; 1 otherwise (NOT_SERVING, unknown service,
// unreachable, timeout), with the reason on stderr. The empty service name (the default) is the
// server as a whole (liveness); "fitgrasp.v1.GraspPlanner" is SERVING once grippers are loaded
// (readiness).
#include <chrono>
#include <cstdio>
#include <string>

#include "grpc/health/v1/health.grpc.pb.h"
#include <CLI/CLI.hpp>
#include <grpcpp/grpcpp.h>

int main(int argc, char** argv) {
  CLI::App app{"fitgrasp-health: exits 0 when the gRPC health service answers SERVING"};
  std::string address;
  std::string service;
  int timeout_ms = 2000;
  app.add_option("--address", address, "host:port of the server")->required();
  app.add_option("--service", service, "Service name (empty = the whole server)")
      ->capture_default_str();
  app.add_option("--timeout-ms", timeout_ms, "Deadline of the check")
      ->capture_default_str()
      ->check(CLI::Range(1, 3'600'000));
  CLI11_PARSE(app, argc, argv);

  const auto channel = grpc::CreateChannel(address, grpc::InsecureChannelCredentials());
  const auto stub = grpc::health::v1::Health::NewStub(channel);
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::milliseconds(timeout_ms));
  grpc::health::v1::HealthCheckRequest request;
  request.set_service(service);
  grpc::health::v1::HealthCheckResponse response;
  const grpc::Status status = stub->Check(&context, request, &response);
  const std::string name = service.empty() ? "(server)" : service;
  if (!status.ok()) {
    std::fprintf(stderr, "fitgrasp-health: %s at %s: %s (code %d)\n", name.c_str(), address.c_str(),
                 status.error_message().c_str(), static_cast<int>(status.error_code()));
    return 1;
  }
  const std::string state =
      grpc::health::v1::HealthCheckResponse::ServingStatus_Name(response.status());
  std::printf("%s %s\n", name.c_str(), state.c_str());
  return response.status() == grpc::health::v1::HealthCheckResponse::SERVING ? 0 : 1;
}
