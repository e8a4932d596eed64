# Routing robots around obstacles in the plane (OMPL 1.5): the obstacle map of a mission
# (the world file's boxes and cylinders, inflated), the planner, and the tracker that
# follows a robot along its path. A plain library: no DDS (components/router wraps it).
find_package(ompl REQUIRED)
add_library(icosa_routing obstacle_map.cpp path_planner.cpp route_tracker.cpp)
add_library(icosa::routing ALIAS icosa_routing)
target_include_directories(icosa_routing PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_include_directories(icosa_routing SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
target_link_libraries(icosa_routing PUBLIC icosa::coordination_domains icosa::sim_world
                                     PRIVATE ${OMPL_LIBRARIES})
icosa_strict(icosa_routing)
