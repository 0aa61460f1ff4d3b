# Shared test helpers: synthetic shapes with known optima, the default gripper, matchers.
add_library(fitgrasp_testing STATIC synthetic.cc)
target_include_directories(fitgrasp_testing PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(fitgrasp_testing PRIVATE FITGRASP_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
target_link_libraries(fitgrasp_testing PUBLIC fitgrasp_gripper fitgrasp_geometry GTest::gmock
  PRIVATE fitgrasp_warnings)

# The default gripper's collision volume, for the planning tests (links the planner library).
add_library(fitgrasp_testing_planning STATIC collision_volume.cc)
target_link_libraries(fitgrasp_testing_planning PUBLIC fitgrasp_testing fitgrasp_planning
  PRIVATE fitgrasp_warnings)
