# The sensor models of the world: what each SUPERball end cap's IMU, tension transducers,
# motor, pressure switch, battery and radio report (docs/sensing.md). No Simbody, no DDS.
icosa_add_library(icosa_sim_sensors
  SOURCES battery.cpp carried_cables.cpp end_cap_motion.cpp end_cap_sensors.cpp energy_meter.cpp
          mounting.cpp
          noise_stream.cpp noisy_channel.cpp robot_sensors.cpp sensor_faults.cpp
          sensor_file.cpp sensor_spec.cpp
  PUBLIC icosa::sim_world icosa::sim_config)
