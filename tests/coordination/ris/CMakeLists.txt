icosa_add_gtest(test_ris_table SOURCES test_ris_table.cpp LIBS icosa::coordination_ris)
icosa_add_gtest(test_bar_ris SOURCES test_bar_ris.cpp LIBS icosa::coordination_ris)
icosa_add_gtest(test_poi_ris SOURCES test_poi_ris.cpp LIBS icosa::coordination_ris)
