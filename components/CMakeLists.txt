add_subdirectory(security)
add_subdirectory(runtime)
add_subdirectory(sensing/estimation)
add_subdirectory(sensing/headless)

# Components that ship with icosa, and their registration by name.
icosa_add_library(icosa_components SOURCES
  builtin_components.cpp
  coordinator/helm_coordinator.cpp
  coordinator/poi_source.cpp
  demo/clock_source.cpp
  demo/demo_commander.cpp
  demo/demo_robot.cpp
  demo/flow_monitor.cpp
  locomotion/flop_roll_locomotion.cpp locomotion/instant_pairing.cpp
  locomotion/muscle_command_sample.cpp
  locomotion/openloop_locomotion.cpp
  locomotion/robot_track.cpp
  mission/mission_picture.cpp
  mission/mission_scorer.cpp
  abstract_world/abstract_world_component.cpp
  abstract_world/abstract_world_spec.cpp
  router/router_component.cpp
  sensing/estimate_message.cpp
  sensing/ground_truth_state.cpp
  sensing/sensor_messages.cpp
  sensing/state_estimator_component.cpp
  world/ground_truth_sample.cpp
  world/robot_ids.cpp
  world/sim_pacer.cpp
  world/topic_limits.cpp
  world/world_sensors.cpp
  world/world_component.cpp
  world/world_map_sample.cpp
  world/world_stepper.cpp
  PUBLIC icosa::components_runtime icosa::sim_geometry icosa::sim_world icosa::sim_abstract
         icosa::sim_sensors icosa::components_sensing_estimation icosa::components_sensing_headless
         icosa::coordination_domains icosa::coordination_helm icosa::coordination_locomotion icosa::coordination_routing
         icosa::coordination_experiments
  PRIVATE nlohmann_json::nlohmann_json)

add_subdirectory(introspection)
add_subdirectory(recorder)
add_subdirectory(viewer)
