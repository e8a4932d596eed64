icosa_add_gtest(test_world_component SOURCES test_world_component.cpp test_mission_file_paths.cpp
                                              test_topic_limits.cpp
                LIBS icosa::components)
