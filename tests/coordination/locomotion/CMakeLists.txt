icosa_add_gtest(test_periodic_signal SOURCES test_periodic_signal.cpp LIBS icosa::locomotion)
