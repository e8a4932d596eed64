# Recording and replay: bags (one SQLite file in rosbag2's sqlite3 layout) of any catalog
# topic's CDR bytes, the recorder and the player on DDS.
find_package(SQLite3 REQUIRED)
add_library(icosa_recorder
  bag_player.cpp
  bag_reader.cpp
  bag_timeline.cpp
  bag_writer.cpp
  raw_sample_codec.cpp
  raw_topic_reader.cpp
  raw_topic_writer.cpp
  sqlite_database.cpp
  topic_recorder.cpp)
add_library(icosa::recorder ALIAS icosa_recorder)
target_link_libraries(icosa_recorder PUBLIC icosa::runtime
                                     PRIVATE SQLite::SQLite3 nlohmann_json::nlohmann_json)
icosa_strict(icosa_recorder)
