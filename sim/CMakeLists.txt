add_subdirectory(config)
add_subdirectory(geometry)
add_subdirectory(model)
add_subdirectory(world)
