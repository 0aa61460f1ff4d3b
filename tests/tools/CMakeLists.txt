# The shipped gripper meshes and the demo part are generated: regenerate them and compare, so a
# change to a generator that would alter a shipped file, or a hand edit of one, fails here.
add_test(NAME shipped_meshes_are_generated
  COMMAND ${CMAKE_COMMAND}
    -DMAKE_GRIPPER=$<TARGET_FILE:make_default_gripper>
    -DMAKE_DEMO_PART=$<TARGET_FILE:make_demo_part>
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/shipped_meshes
    -P ${CMAKE_CURRENT_SOURCE_DIR}/shipped_meshes.cmake)

# `fitgrasp plan --set align_pads=1` on a tool set says which grippers the pad alignment cannot
# serve (curved fingertips) instead of skipping them unseen, and names no flat-pad gripper.
add_test(NAME plan_notes_align_pads_on_curved_fingertips
  COMMAND fitgrasp plan --scene ${PROJECT_SOURCE_DIR}/data/demo/scene --gripper default,flat_pad
    --set align_pads=1 --max-isf-runs 8 --quiet)
set_tests_properties(plan_notes_align_pads_on_curved_fingertips PROPERTIES
  PASS_REGULAR_EXPRESSION "gripper 'default' has curved contact faces"
  FAIL_REGULAR_EXPRESSION "gripper 'flat_pad' has curved"
  ENVIRONMENT "FITGRASP_SOURCE_ROOT=${PROJECT_SOURCE_DIR}")

# Without a bin model or a region of interest the seeds come from the whole cloud: on a cloud over
# half a metre across `fitgrasp plan` says so and names --roi (the demo cloud, 0.32 m across,
# scaled by 2); with --roi it says nothing.
add_test(NAME plan_notes_a_cloud_without_bin_or_roi
  COMMAND fitgrasp plan --cloud ${PROJECT_SOURCE_DIR}/data/demo/scene/cloud.pcd --unit-scale 2
    --max-isf-runs 4 --quiet)
set_tests_properties(plan_notes_a_cloud_without_bin_or_roi PROPERTIES
  PASS_REGULAR_EXPRESSION "no bin model and no --roi: seeds are drawn from the whole cloud"
  ENVIRONMENT "FITGRASP_SOURCE_ROOT=${PROJECT_SOURCE_DIR}")
add_test(NAME plan_with_roi_has_no_region_note
  COMMAND fitgrasp plan --cloud ${PROJECT_SOURCE_DIR}/data/demo/scene/cloud.pcd --unit-scale 2
    --roi -0.2,-0.2,1.0,0.2,0.2,1.4 --max-isf-runs 4 --quiet)
set_tests_properties(plan_with_roi_has_no_region_note PROPERTIES
  FAIL_REGULAR_EXPRESSION "no bin model and no --roi"
  ENVIRONMENT "FITGRASP_SOURCE_ROOT=${PROJECT_SOURCE_DIR}")
