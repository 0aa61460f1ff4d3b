# fitgrasp_evaluation: scores planned grasps against a simulated scene's ground truth
# (docs/evaluation.md): collision of the whole gripper and its approach, contact on one object,
# force closure (qhull), summaries and overlays. Public headers expose no FCL, qhull or OpenCV.
find_package(Qhull CONFIG REQUIRED)
fitgrasp_add_library(fitgrasp_evaluation
  SOURCES
    evaluation_report.cc
    evaluation_summary.cc
    force_closure.cc
    grasp_evaluator.cc
    grasp_lines.cc
    grasp_overlay.cc
    ground_truth_scene.cc
    mesh_surface_query.cc
  PUBLIC_DEPS fitgrasp_sim fitgrasp_gripper fitgrasp_geometry absl::status absl::statusor
  PRIVATE_DEPS fitgrasp_collision fitgrasp_common Qhull::qhull_r nlohmann_json::nlohmann_json
    absl::strings absl::str_format fitgrasp_image opencv_core opencv_imgproc)
