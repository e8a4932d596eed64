icosa_add_gtest(test_bar_rewards SOURCES test_bar_rewards.cpp
                LIBS icosa::coordination_rewards)
icosa_add_gtest(test_poi_rewards SOURCES test_poi_rewards.cpp
                LIBS icosa::coordination_rewards)
icosa_add_gtest(test_information_mask SOURCES test_information_mask.cpp
                LIBS icosa::coordination_rewards)
