# Simulator tests (ctest -R sim): object library, bin, drop-and-settle (FCL oracles), rendering, sensor, scenes.
add_library(fitgrasp_sim_test_oracles STATIC mesh_oracles.cc fcl_oracle.cc)
target_link_libraries(fitgrasp_sim_test_oracles PUBLIC fitgrasp_geometry
  PRIVATE fitgrasp_warnings fcl absl::strings)
set(_sim_deps fitgrasp_sim fitgrasp_sim_test_oracles)
fitgrasp_add_test(sim_object_library_test SOURCES object_library_test.cc DEPS ${_sim_deps})
fitgrasp_add_test(sim_bin_model_test SOURCES bin_model_test.cc DEPS ${_sim_deps})
fitgrasp_add_test(sim_object_placer_test SOURCES object_placer_test.cc DEPS ${_sim_deps})
fitgrasp_add_test(sim_depth_renderer_test SOURCES depth_renderer_test.cc DEPS ${_sim_deps})
fitgrasp_add_test(sim_depth_sensor_test SOURCES depth_sensor_test.cc DEPS ${_sim_deps})
fitgrasp_add_test(sim_depth_png_test SOURCES depth_png_test.cc DEPS ${_sim_deps})
fitgrasp_add_test(sim_camera_rig_test SOURCES camera_rig_test.cc DEPS ${_sim_deps})
fitgrasp_add_test(sim_cloud_fusion_test SOURCES cloud_fusion_test.cc DEPS ${_sim_deps})
fitgrasp_add_test(sim_scene_generator_test SOURCES scene_generator_test.cc DEPS ${_sim_deps})
fitgrasp_add_test(sim_scene_writer_test SOURCES scene_writer_test.cc DEPS ${_sim_deps})
fitgrasp_add_test(sim_fitgrasp_sim_cli_test SOURCES fitgrasp_sim_cli_test.cc)
target_compile_definitions(sim_fitgrasp_sim_cli_test PRIVATE
  FITGRASP_SIM_BINARY="$<TARGET_FILE:fitgrasp-sim>")
add_dependencies(sim_fitgrasp_sim_cli_test fitgrasp-sim)
