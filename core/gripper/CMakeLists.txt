# fitgrasp_gripper: gripper description (YAML + meshes) and the sampled model used by ISF.
fitgrasp_add_library(fitgrasp_gripper
  SOURCES gripper_model.cc gripper_yaml.cc
  PUBLIC_DEPS fitgrasp_geometry
  PRIVATE_DEPS yaml-cpp fitgrasp_common)
