icosa_add_gtest(test_task_state SOURCES test_task_state.cpp LIBS icosa::coordination_rolling)
icosa_add_gtest(test_quadrant_state SOURCES test_quadrant_state.cpp
                LIBS icosa::coordination_rolling)
icosa_add_gtest(test_helm_policy SOURCES test_helm_policy.cpp LIBS icosa::coordination_rolling)
icosa_add_gtest(test_rolling_poi_domain SOURCES test_rolling_poi_domain.cpp
                LIBS icosa::coordination_rolling)
icosa_add_gtest(test_rolling_learning SOURCES test_rolling_learning.cpp
                LIBS icosa::coordination_rolling)
icosa_add_gtest(test_rolling_experiments SOURCES test_rolling_experiments.cpp
                LIBS icosa::coordination_rolling)
target_compile_definitions(test_rolling_experiments PRIVATE
                           ICOSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
