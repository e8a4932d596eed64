icosa_add_gtest(test_statistics SOURCES test_statistics.cpp
  LIBS icosa::coordination_experiments)
icosa_add_gtest(test_aggregation SOURCES test_aggregation.cpp
  LIBS icosa::coordination_experiments)
icosa_add_gtest(test_run_seed SOURCES test_run_seed.cpp
  LIBS icosa::coordination_experiments)
icosa_add_gtest(test_experiment_file SOURCES test_experiment_file.cpp
  LIBS icosa::coordination_experiments)
icosa_add_gtest(test_progress_line SOURCES test_progress_line.cpp
  LIBS icosa::coordination_experiments)
icosa_add_gtest(test_gnuplot_plot SOURCES test_gnuplot_plot.cpp test_gnuplot_script.cpp
  LIBS icosa::coordination_experiments)
icosa_add_gtest(test_experiment_runner SOURCES test_experiment_runner.cpp test_parallel_for.cpp
  LIBS icosa::coordination_experiments)
