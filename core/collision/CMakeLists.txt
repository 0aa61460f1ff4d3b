# fitgrasp_collision: FCL models of the gripper and of meshes (the FCL bridge of the core).
# FCL is a PUBLIC dependency: callers build fcl::CollisionObjectd obstacles (meshes, octrees) to
# query against. gripper_collision.h only forward-declares FCL; fcl_mesh.h includes it.
fitgrasp_add_library(fitgrasp_collision
  SOURCES fcl_mesh.cc gripper_collision.cc sweep_schedule.cc winding_number.cc
  PUBLIC_DEPS fitgrasp_gripper fitgrasp_geometry fcl absl::status absl::statusor absl::strings)
