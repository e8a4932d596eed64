add_subdirectory(config)
add_subdirectory(geometry)
add_subdirectory(model)
add_subdirectory(world)
add_subdirectory(sensors)
add_subdirectory(abstract)

# icosa::sim: the simulator as one target (the Simbody world and the rolling world).
add_library(icosa_sim INTERFACE)
add_library(icosa::sim ALIAS icosa_sim)
target_link_libraries(icosa_sim INTERFACE icosa::sim_world icosa::sim_abstract)
