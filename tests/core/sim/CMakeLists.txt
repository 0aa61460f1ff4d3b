# Simulator tests: object library, bin, drop-and-settle (FCL oracles), rendering, sensor, scenes.
add_library(fitgrasp_sim_test_oracles STATIC mesh_oracles.cc fcl_oracle.cc)
target_link_libraries(fitgrasp_sim_test_oracles PUBLIC fitgrasp_geometry
  PRIVATE fitgrasp_warnings fcl absl::strings)
set(_sim_deps fitgrasp_sim fitgrasp_sim_test_oracles)
fitgrasp_add_test(object_library_test DEPS ${_sim_deps})
fitgrasp_add_test(bin_model_test DEPS ${_sim_deps})
fitgrasp_add_test(object_placer_test DEPS ${_sim_deps})
fitgrasp_add_test(depth_renderer_test DEPS ${_sim_deps})
fitgrasp_add_test(depth_sensor_test DEPS ${_sim_deps})
fitgrasp_add_test(depth_png_test DEPS ${_sim_deps})
fitgrasp_add_test(camera_rig_test DEPS ${_sim_deps})
fitgrasp_add_test(cloud_fusion_test DEPS ${_sim_deps})
fitgrasp_add_test(scene_generator_test DEPS ${_sim_deps})
fitgrasp_add_test(scene_writer_test DEPS ${_sim_deps})
fitgrasp_add_test(fitgrasp_sim_cli_test)
target_compile_definitions(fitgrasp_sim_cli_test PRIVATE
  FITGRASP_SIM_BINARY="$<TARGET_FILE:fitgrasp-sim>")
add_dependencies(fitgrasp_sim_cli_test fitgrasp-sim)
