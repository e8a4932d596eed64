icosa_add_gtest(test_mission_scorer SOURCES test_mission_scorer.cpp LIBS icosa::components)
