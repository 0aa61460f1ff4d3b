# Command-line tools around the core library.
add_executable(make_default_gripper make_default_gripper.cc)
target_link_libraries(make_default_gripper PRIVATE fitgrasp_geometry fitgrasp_warnings CLI11::CLI11)
add_executable(make_demo_part make_demo_part.cc)
target_link_libraries(make_demo_part PRIVATE fitgrasp_geometry fitgrasp_warnings CLI11::CLI11)
add_executable(fitgrasp fitgrasp_cli.cc)
target_link_libraries(fitgrasp PRIVATE fitgrasp_planning fitgrasp_render fitgrasp_sim fitgrasp_fitting fitgrasp_common fitgrasp_warnings
  CLI11::CLI11 nlohmann_json::nlohmann_json)
add_executable(fitgrasp-sim fitgrasp_sim.cc)
target_link_libraries(fitgrasp-sim PRIVATE fitgrasp_sim fitgrasp_warnings CLI11::CLI11
  nlohmann_json::nlohmann_json)
add_executable(fitgrasp-eval fitgrasp_eval.cc)
target_link_libraries(fitgrasp-eval PRIVATE fitgrasp_evaluation fitgrasp_common fitgrasp_warnings
  CLI11::CLI11)
