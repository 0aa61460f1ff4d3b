# fitgrasp_common: status macros, bundled-data lookup.
fitgrasp_add_library(fitgrasp_common
  SOURCES data_path.cc thread_pool.cc
  PUBLIC_DEPS absl::status absl::statusor Threads::Threads)
target_compile_definitions(fitgrasp_common PRIVATE FITGRASP_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
