icosa_add_gtest(test_parameters SOURCES test_parameters.cpp test_container_path.cpp
                                         test_robot_ids_parameter.cpp LIBS icosa::components_runtime)
icosa_add_gtest(test_container_config SOURCES test_container_config.cpp LIBS icosa::components_runtime)
icosa_add_gtest(test_executor SOURCES test_executor.cpp LIBS icosa::components_runtime)
icosa_add_gtest(test_pubsub SOURCES test_pubsub.cpp LIBS icosa::components_runtime)
icosa_add_gtest(test_container SOURCES test_container.cpp LIBS icosa::components)

# The peer process of the inter-process tests.
add_executable(runtime_relay_peer relay_peer.cpp)
target_link_libraries(runtime_relay_peer PRIVATE icosa::components_runtime)
icosa_strict(runtime_relay_peer)
icosa_add_gtest(test_interprocess SOURCES test_interprocess.cpp LIBS icosa::components_runtime)
target_compile_definitions(test_interprocess PRIVATE ICOSA_RELAY_PEER="$<TARGET_FILE:runtime_relay_peer>")
add_dependencies(test_interprocess runtime_relay_peer)
icosa_add_gtest(test_log_topic SOURCES test_log_topic.cpp test_fastdds_log.cpp LIBS icosa::components_runtime)
