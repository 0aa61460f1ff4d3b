# fitgrasp_proto_convert: the only mapping between the fitgrasp.v1 messages and C++ types.
fitgrasp_add_library(fitgrasp_proto_convert
  SOURCES convert.cc service_types.cc
  PUBLIC_DEPS fitgrasp_proto fitgrasp_planning absl::status absl::statusor
  PRIVATE_DEPS absl::strings absl::str_format)
