icosa_add_gtest(test_periodic_signal SOURCES test_periodic_signal.cpp LIBS icosa::locomotion)
icosa_add_gtest(test_openloop_evaluator SOURCES test_openloop_evaluator.cpp LIBS icosa::locomotion)
icosa_add_gtest(test_openloop_experiment SOURCES test_openloop_experiment.cpp LIBS icosa::locomotion)
target_compile_definitions(test_openloop_experiment PRIVATE ICOSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
