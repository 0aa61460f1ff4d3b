# The shipped gripper meshes and the demo part are generated: regenerate them and compare, so a
# change to a generator that would alter a shipped file, or a hand edit of one, fails here.
add_test(NAME shipped_meshes_are_generated
  COMMAND ${CMAKE_COMMAND}
    -DMAKE_GRIPPER=$<TARGET_FILE:make_default_gripper>
    -DMAKE_DEMO_PART=$<TARGET_FILE:make_demo_part>
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/shipped_meshes
    -P ${CMAKE_CURRENT_SOURCE_DIR}/shipped_meshes.cmake)
