add_subdirectory(icosa)
add_subdirectory(cyclone_robot)
