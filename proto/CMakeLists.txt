# The public API (fitgrasp/v1/*.proto) as C++: messages + gRPC stubs, generated at build time.
# Generated code is compiled without our warning set (-Werror would trip on it) and its include
# folder is a SYSTEM include, so our targets can include it under their own warnings.

# fitgrasp_add_proto_library(name IMPORT_DIR dir PROTOS a.proto ...): protoc + grpc_cpp_plugin on
# PROTOS (paths relative to IMPORT_DIR, which is also the import root) into a static library.
function(fitgrasp_add_proto_library name)
  cmake_parse_arguments(ARG "" "IMPORT_DIR" "PROTOS" ${ARGN})
  set(out_dir "${CMAKE_CURRENT_BINARY_DIR}/${name}_gen")
  set(sources "")
  set(abs_protos "")
  foreach(proto ${ARG_PROTOS})
    string(REGEX REPLACE "\\.proto$" "" stem "${proto}")
    set(generated
      "${out_dir}/${stem}.pb.cc" "${out_dir}/${stem}.pb.h"
      "${out_dir}/${stem}.grpc.pb.cc" "${out_dir}/${stem}.grpc.pb.h")
    add_custom_command(
      OUTPUT ${generated}
      COMMAND ${CMAKE_COMMAND} -E make_directory "${out_dir}"
      COMMAND protobuf::protoc
        --proto_path=${ARG_IMPORT_DIR}
        --cpp_out=${out_dir}
        --grpc_out=${out_dir}
        --plugin=protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>
        "${ARG_IMPORT_DIR}/${proto}"
      DEPENDS "${ARG_IMPORT_DIR}/${proto}" protobuf::protoc gRPC::grpc_cpp_plugin
      COMMENT "protoc ${proto}"
      VERBATIM)
    list(APPEND sources ${generated})
    list(APPEND abs_protos "${ARG_IMPORT_DIR}/${proto}")
  endforeach()
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} SYSTEM PUBLIC "${out_dir}")
  target_link_libraries(${name} PUBLIC gRPC::grpc++ protobuf::libprotobuf)
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# fitgrasp.v1: the service the server implements and the client calls.
fitgrasp_add_proto_library(fitgrasp_proto
  IMPORT_DIR "${CMAKE_CURRENT_SOURCE_DIR}"
  PROTOS fitgrasp/v1/types.proto fitgrasp/v1/grasp_planner_service.proto)

# grpc.health.v1 client stubs (from Debian's grpc-proto) for fitgrasp-health and the tests. The
# server itself uses the health service compiled into libgrpc++.
find_path(FITGRASP_GRPC_PROTO_DIR grpc/health/v1/health.proto
  PATHS /usr/share/grpc-proto REQUIRED
  DOC "Folder holding grpc/health/v1/health.proto (Debian package grpc-proto)")
fitgrasp_add_proto_library(fitgrasp_health_proto
  IMPORT_DIR "${FITGRASP_GRPC_PROTO_DIR}"
  PROTOS grpc/health/v1/health.proto)

add_subdirectory(convert)
