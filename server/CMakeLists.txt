# fitgrasp-server (the gRPC service) and fitgrasp-health (its probe). docs/service.md.
fitgrasp_add_library(fitgrasp_server
  SOURCES
    admission.cc
    call_info.cc
    grasp_planner_service.cc
    grasp_server.cc
    grpc_status.cc
    health_reporter.cc
    model_registry.cc
    plan_runner.cc
    plan_stream_reactor.cc
    pooled_unary_reactor.cc
    server_config.cc
    service_metrics.cc
    sha256.cc
  PUBLIC_DEPS fitgrasp_proto_convert fitgrasp_planning fitgrasp_gripper fitgrasp_common
    gRPC::grpc++ prometheus-cpp::pull
  PRIVATE_DEPS gRPC::grpc++_reflection spdlog::spdlog yaml-cpp OpenSSL::Crypto absl::strings
    absl::str_format)
target_compile_definitions(fitgrasp_server PRIVATE FITGRASP_VERSION="${PROJECT_VERSION}")

add_executable(fitgrasp-server main.cc)
target_link_libraries(fitgrasp-server PRIVATE fitgrasp_server fitgrasp_warnings CLI11::CLI11
  spdlog::spdlog)

add_executable(fitgrasp-health health_probe.cc)
target_link_libraries(fitgrasp-health PRIVATE fitgrasp_health_proto fitgrasp_warnings CLI11::CLI11)
