add_subdirectory(runtime)
add_subdirectory(introspection)
add_subdirectory(demo)
add_subdirectory(world)
