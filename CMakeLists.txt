cmake_minimum_required(VERSION 3.25)
project(fitgrasp VERSION 0.1.0 LANGUAGES C CXX)

# fitgrasp: grasp planning for customized parallel-jaw grippers (RCNN-ISF).
# Layout and conventions: README.md and docs/. Build: scripts/build.sh (Ninja, ccache, -j2).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

option(FITGRASP_BUILD_TESTS "Build the unit and integration tests" ON)
option(FITGRASP_BUILD_BENCH "Build the Google Benchmark benchmarks" ON)
set(FITGRASP_SANITIZE "" CACHE STRING "Sanitizers, e.g. address;undefined  or  thread")

include(cmake/FitgraspHelpers.cmake)

# Third-party libraries, all from Debian 12, always through imported targets (-isystem).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(absl REQUIRED)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nanoflann REQUIRED)
find_package(fcl REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(PNG REQUIRED)
# Debian's VTK (pulled in by PCL's io) links MPI::MPI_C without finding MPI itself.
find_package(MPI REQUIRED COMPONENTS C)
find_package(PCL 1.13 REQUIRED COMPONENTS common io kdtree search features filters sample_consensus segmentation)
find_package(Threads REQUIRED)
# RPC (server/, client/, proto/): gRPC and protobuf, Prometheus metrics, OpenSSL for checksums.
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)
find_package(prometheus-cpp CONFIG REQUIRED)
find_package(OpenSSL REQUIRED)

add_subdirectory(core)
add_subdirectory(proto)
add_subdirectory(server)
add_subdirectory(client)
add_subdirectory(tools)

if(FITGRASP_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(FITGRASP_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
