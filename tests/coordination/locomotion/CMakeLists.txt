icosa_add_gtest(test_periodic_signal SOURCES test_periodic_signal.cpp LIBS icosa::locomotion)
icosa_add_gtest(test_openloop_evaluator SOURCES test_openloop_evaluator.cpp LIBS icosa::locomotion)
