icosa_add_gtest(test_coevolution SOURCES test_coevolution.cpp LIBS icosa::coevolution)
