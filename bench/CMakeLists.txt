# Google Benchmark micro-benchmarks. Performance targets are checked here, never in unit tests.
function(fitgrasp_add_benchmark name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE fitgrasp_warnings fitgrasp_testing ${ARGN} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE FITGRASP_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
endfunction()

fitgrasp_add_benchmark(isf_benchmark fitgrasp_fitting)
fitgrasp_add_benchmark(planner_benchmark fitgrasp_planning fitgrasp_sim)
# Starts the real server through the tests' helper (tests/server), so only with the tests.
if(TARGET fitgrasp_server_testing)
  fitgrasp_add_benchmark(service_benchmark fitgrasp_client fitgrasp_server_testing
    fitgrasp_planning fitgrasp_proto_convert)
endif()
