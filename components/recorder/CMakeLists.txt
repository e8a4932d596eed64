# Recording and replay: bags (one SQLite file in rosbag2's sqlite3 layout) of any catalog
# topic's CDR bytes, the recorder and the player on DDS.
find_package(SQLite3 REQUIRED)
icosa_add_library(icosa_components_recorder SOURCES
  bag_player.cpp
  bag_reader.cpp
  bag_timeline.cpp
  bag_writer.cpp
  raw_sample_codec.cpp
  raw_topic_reader.cpp
  raw_topic_writer.cpp
  sqlite_database.cpp
  topic_recorder.cpp
  PUBLIC icosa::components_runtime
  PRIVATE SQLite::SQLite3 nlohmann_json::nlohmann_json)
