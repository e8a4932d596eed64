icosa_add_gtest(test_action_value_learner SOURCES test_action_value_learner.cpp
                LIBS icosa::coordination_stateless)
icosa_add_gtest(test_stateless_experiments SOURCES test_stateless_experiments.cpp
                LIBS icosa::coordination_stateless)
