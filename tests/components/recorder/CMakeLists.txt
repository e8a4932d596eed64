find_package(SQLite3 REQUIRED)
icosa_add_gtest(test_bag_storage SOURCES test_bag_storage.cpp LIBS icosa::recorder SQLite::SQLite3)
icosa_add_gtest(test_record_play SOURCES test_record_play.cpp LIBS icosa::recorder)
