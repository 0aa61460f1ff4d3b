# Warnings for our own targets only (never for generated protobuf code).
add_library(fitgrasp_warnings INTERFACE)
target_compile_options(fitgrasp_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Woverloaded-virtual
  -Wold-style-cast -Wconversion -Wno-sign-conversion -Werror)

if(FITGRASP_SANITIZE)
  string(REPLACE ";" "," _fitgrasp_san "${FITGRASP_SANITIZE}")
  add_compile_options(-fsanitize=${_fitgrasp_san} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${_fitgrasp_san})
endif()

# The repository root, so tests and tools find bundled data (grippers/, data/).
set(FITGRASP_SOURCE_ROOT "${PROJECT_SOURCE_DIR}")

# fitgrasp_add_library(name SOURCES ... PUBLIC_DEPS ... PRIVATE_DEPS ...)
function(fitgrasp_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE fitgrasp_warnings ${ARG_PRIVATE_DEPS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# fitgrasp_add_test(name SOURCES ... DEPS ... [LABELS ...]): one GoogleTest binary = one ctest entry.
function(fitgrasp_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  if(NOT ARG_SOURCES)
    set(ARG_SOURCES ${name}.cc)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE fitgrasp_warnings fitgrasp_testing ${ARG_DEPS} GTest::gmock GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE FITGRASP_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT "FITGRASP_SOURCE_ROOT=${PROJECT_SOURCE_DIR}")
  if(ARG_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}")
  endif()
endfunction()
