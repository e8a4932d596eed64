add_subdirectory(cli)
add_subdirectory(cyclone_robot)
