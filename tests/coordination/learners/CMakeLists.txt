icosa_add_gtest(test_tile_coder SOURCES test_tile_coder.cpp LIBS icosa::coordination_learners)
icosa_add_gtest(test_sarsa SOURCES test_sarsa.cpp LIBS icosa::coordination_learners)
