# fitgrasp_client: the thin C++ client of fitgrasp-server (docs/service.md).
fitgrasp_add_library(fitgrasp_client
  SOURCES grasp_client.cc grpc_status.cc
  PUBLIC_DEPS fitgrasp_proto_convert gRPC::grpc++ absl::status absl::statusor
  PRIVATE_DEPS absl::strings absl::str_format)

# `fitgrasp plan --server HOST:PORT` plans through this library. tools/ is added after this
# folder, so the link is made once the top-level CMakeLists.txt has been read.
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR}
  CALL target_link_libraries fitgrasp PRIVATE fitgrasp_client)
