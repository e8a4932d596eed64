add_executable(icosa
  bag_info_command.cpp
  cli_common.cpp
  component_parameters_output.cpp
  learn_command.cpp
  log_command.cpp
  main.cpp
  node_command.cpp
  play_command.cpp
  policy_command.cpp
  flop_roll_sim_policy.cpp
  openloop_sim_policy.cpp
  ris_command.cpp
  run_command.cpp
  security_command.cpp
  sense_command.cpp
  sim_command.cpp
  sim_policy.cpp
  policy_trials_command.cpp
  record_command.cpp
  topic_commands.cpp
  topic_follower.cpp
  trajectory_csv.cpp
  view_command.cpp)
target_link_libraries(icosa PRIVATE icosa::components icosa::components_introspection icosa::sim_world
                            icosa::components_security icosa::components_recorder icosa::components_viewer CLI11::CLI11)
target_link_libraries(icosa PRIVATE icosa::coordination_ris icosa::coordination_experiments)
target_link_libraries(icosa PRIVATE icosa::coordination_builtin icosa::coordination_locomotion
  icosa::coordination_locomotion_mpi icosa::components_sensing_headless)
icosa_strict(icosa)
