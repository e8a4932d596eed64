# One test binary per library, its files compiled together (unity batches): sim/ is DDS-free,
# so its cases need no domain of their own and run in parallel (NO_DDS).
icosa_add_gtest(test_sim_config NO_DDS LIBS icosa::sim_config SOURCES
  config/test_atomic_file.cpp config/test_enum_names.cpp config/test_parameter_reader.cpp
  config/test_yaml_limits.cpp)
icosa_add_gtest(test_sim_geometry NO_DDS LIBS icosa::sim_geometry SOURCES
  geometry/test_icosahedron.cpp geometry/test_segment_closest.cpp)
icosa_add_gtest(test_sim_model NO_DDS LIBS icosa::sim_model SOURCES
  model/test_rod_inertia.cpp model/test_tensegrity_model.cpp)
icosa_add_gtest(test_sim_world NO_DDS LIBS icosa::sim_world SOURCES
  world/test_body_orientation.cpp world/test_collisions.cpp world/test_episode.cpp
  world/test_faults.cpp world/test_friction.cpp world/test_motor_work.cpp world/test_stick_slip_friction.cpp
  world/test_terrain.cpp world/test_world.cpp world/test_world_file.cpp
  world/test_world_state.cpp)
target_compile_definitions(test_sim_world PRIVATE ICOSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
icosa_add_gtest(test_sim_sensors NO_DDS LIBS icosa::sim_sensors SOURCES
  sensors/test_battery_and_beacons.cpp sensors/test_imu.cpp sensors/test_mounting.cpp
  sensors/test_noisy_channel.cpp sensors/test_robot_sensors.cpp sensors/test_sensor_file.cpp
  sensors/test_energy_meter.cpp)
icosa_add_gtest(test_sim_abstract NO_DDS LIBS icosa::sim_abstract SOURCES
  abstract/test_abstract_world.cpp)

# The tools that made the fixtures under world/fixtures (see each file's header).
add_executable(make_flop_table world/tools/make_flop_table.cpp)
target_link_libraries(make_flop_table PRIVATE icosa::sim_world)
icosa_strict(make_flop_table)
