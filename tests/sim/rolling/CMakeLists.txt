icosa_add_gtest(test_rolling_world SOURCES test_rolling_world.cpp LIBS icosa::sim_rolling)
