# Evaluation tests build their own small scene folders (tests/core/evaluation/synthetic_scene.h)
# in a temp dir: a cylinder, boxes, a bin and a camera, so they do not need the simulator.
add_library(fitgrasp_evaluation_testing STATIC synthetic_scene.cc)
target_link_libraries(fitgrasp_evaluation_testing
  PUBLIC fitgrasp_evaluation fitgrasp_sim fitgrasp_testing
  PRIVATE fitgrasp_warnings fitgrasp_image opencv_core)

fitgrasp_add_test(evaluation_mesh_surface_query_test SOURCES mesh_surface_query_test.cc
  DEPS fitgrasp_evaluation)
fitgrasp_add_test(evaluation_force_closure_test SOURCES force_closure_test.cc
  DEPS fitgrasp_evaluation)
fitgrasp_add_test(evaluation_grasp_lines_test SOURCES grasp_lines_test.cc
  DEPS fitgrasp_evaluation)
fitgrasp_add_test(evaluation_ground_truth_scene_test SOURCES ground_truth_scene_test.cc
  DEPS fitgrasp_evaluation_testing)
fitgrasp_add_test(grasp_evaluator_test DEPS fitgrasp_evaluation_testing)
fitgrasp_add_test(evaluation_summary_test DEPS fitgrasp_evaluation)
fitgrasp_add_test(evaluation_report_test DEPS fitgrasp_evaluation)
fitgrasp_add_test(evaluation_overlay_test SOURCES grasp_overlay_test.cc
  DEPS fitgrasp_evaluation_testing fitgrasp_image opencv_core)
fitgrasp_add_test(fitgrasp_eval_cli_test DEPS fitgrasp_evaluation_testing)
add_dependencies(fitgrasp_eval_cli_test fitgrasp-eval)
target_compile_definitions(fitgrasp_eval_cli_test PRIVATE
  FITGRASP_EVAL_BINARY="$<TARGET_FILE:fitgrasp-eval>")
