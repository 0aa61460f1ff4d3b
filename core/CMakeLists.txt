# fitgrasp core: the planner as a plain C++ library (no gRPC, no protobuf, no sockets).
add_subdirectory(common)
add_subdirectory(geometry)
add_subdirectory(gripper)
add_subdirectory(fitting)
add_subdirectory(sim)
add_subdirectory(planning)
add_subdirectory(collision)
add_subdirectory(evaluation)
