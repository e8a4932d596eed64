# The component framework over Fast DDS: participant, QoS presets, typed
# publishers/subscriptions, executor and clocks, lifecycle, parameters, the
# registry and the container.
icosa_add_library(icosa_components_runtime SOURCES
  clock.cpp
  component.cpp
  component_registry.cpp
  container.cpp
  container_config.cpp
  container_path.cpp
  executor.cpp
  fastdds_log_capture.cpp
  lifecycle.cpp
  log_publisher.cpp
  message_time.cpp
  parameter_listing.cpp
  parameters.cpp
  participant.cpp
  plugin_loader.cpp
  qos_preset.cpp
  robot_ids_parameter.cpp
  sim_clock_feed.cpp
  state_source.cpp
  sample_source.cpp
  security_properties.cpp
  status_announcer.cpp
  subscription.cpp
  termination_signal.cpp
  writer_handle.cpp
  topics.cpp
  PUBLIC icosa::idl icosa::sim_config fmt::fmt Threads::Threads
  PRIVATE icosa::components_security ${CMAKE_DL_LIBS})
