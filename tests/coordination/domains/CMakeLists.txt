icosa_add_gtest(test_poi_field SOURCES test_poi_field.cpp LIBS icosa::coordination_domains)
icosa_add_gtest(test_poi_layout SOURCES test_poi_layout.cpp
                LIBS icosa::coordination_domains)
icosa_add_gtest(test_bar_problem SOURCES test_bar_problem.cpp
                LIBS icosa::coordination_domains)
