# Routing robots around obstacles in the plane (OMPL 1.5): the obstacle map of a mission
# (the world file's boxes and cylinders, inflated), the planner, and the tracker that
# follows a robot along its path. A plain library: no DDS (components/router wraps it).
find_package(ompl REQUIRED)
icosa_add_library(icosa_coordination_routing
  SOURCES obstacle_map.cpp path_planner.cpp route_tracker.cpp
  PUBLIC icosa::coordination_domains icosa::sim_world
  PRIVATE ${OMPL_LIBRARIES})
target_include_directories(icosa_coordination_routing SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
