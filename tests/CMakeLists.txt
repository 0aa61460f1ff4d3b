add_subdirectory(testing)
add_subdirectory(core)
add_subdirectory(server)
add_subdirectory(client)
