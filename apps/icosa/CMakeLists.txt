add_executable(icosa
  cli_common.cpp
  main.cpp
  node_command.cpp
  run_command.cpp
  sim_command.cpp
  topic_commands.cpp)
target_link_libraries(icosa PRIVATE icosa::components icosa::introspection icosa::sim_world CLI11::CLI11)
icosa_strict(icosa)
