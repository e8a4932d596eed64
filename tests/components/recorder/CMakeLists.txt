find_package(SQLite3 REQUIRED)
icosa_add_gtest(test_bag_storage SOURCES test_bag_storage.cpp LIBS icosa::components_recorder SQLite::SQLite3)
icosa_add_gtest(test_record_play SOURCES test_record_play.cpp LIBS icosa::components_recorder)
# Bad bags (jumping timestamps, undecodable samples, broken tables) through the real `icosa play`
# and `icosa bag info`.
icosa_add_gtest(test_play_bad_bags SOURCES test_play_bad_bags.cpp
                LIBS icosa::components_recorder SQLite::SQLite3 nlohmann_json::nlohmann_json)
target_compile_definitions(test_play_bad_bags PRIVATE ICOSA_CLI="$<TARGET_FILE:icosa>"
                                                      ICOSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_play_bad_bags icosa)
icosa_add_gtest(test_bag_timeline SOURCES test_bag_timeline.cpp LIBS icosa::components_recorder)
