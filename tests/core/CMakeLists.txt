add_subdirectory(geometry)
add_subdirectory(gripper)
add_subdirectory(fitting)
add_subdirectory(sim)
