# Server tests: unit tests of the config, conversions and model registry, and integration tests
# that start the real fitgrasp-server binary on 127.0.0.1 with ephemeral ports.

# The server binary as a child process (also used by tests/client and bench/).
add_library(fitgrasp_server_testing STATIC server_process.cc)
target_include_directories(fitgrasp_server_testing PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fitgrasp_server_testing
  PUBLIC fitgrasp_testing fitgrasp_health_proto fitgrasp_proto absl::statusor
  PRIVATE fitgrasp_warnings fitgrasp_gripper absl::strings)
target_compile_definitions(fitgrasp_server_testing PRIVATE
  FITGRASP_SOURCE_ROOT="${PROJECT_SOURCE_DIR}"
  FITGRASP_SERVER_BINARY="$<TARGET_FILE:fitgrasp-server>"
  FITGRASP_HEALTH_BINARY="$<TARGET_FILE:fitgrasp-health>"
  FITGRASP_CLI_BINARY="$<TARGET_FILE:fitgrasp>")
add_dependencies(fitgrasp_server_testing fitgrasp-server fitgrasp-health fitgrasp)

# Reflection client stubs, for the reflection test only (the server binary must not contain a
# second copy of reflection.proto: libgrpc++_reflection has it).
fitgrasp_add_proto_library(fitgrasp_reflection_test_proto
  IMPORT_DIR "${FITGRASP_GRPC_PROTO_DIR}"
  PROTOS grpc/reflection/v1alpha/reflection.proto)

fitgrasp_add_test(server_config_test DEPS fitgrasp_server)
fitgrasp_add_test(proto_convert_test DEPS fitgrasp_proto_convert)
fitgrasp_add_test(model_registry_test DEPS fitgrasp_server fitgrasp_server_testing)
fitgrasp_add_test(server_plan_test DEPS fitgrasp_server_testing fitgrasp_client fitgrasp_planning
  LABELS integration TIMEOUT 600)
fitgrasp_add_test(server_bad_input_test DEPS fitgrasp_server_testing fitgrasp_client
  fitgrasp_proto_convert LABELS integration TIMEOUT 600)
fitgrasp_add_test(server_lifecycle_test DEPS fitgrasp_server_testing fitgrasp_client
  fitgrasp_reflection_test_proto LABELS integration TIMEOUT 600)
