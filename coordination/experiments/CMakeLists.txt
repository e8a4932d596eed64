# Experiment files and their runner (`icosa learn coordinate`): kinds registry, parallel
# resumable runs, mean/standard-error aggregation, CSV/JSON outputs and gnuplot figures.
icosa_add_library(icosa_coordination_experiments SOURCES
  aggregation.cpp
  experiment_file.cpp
  experiment_kind.cpp
  experiment_runner.cpp
  gnuplot_plot.cpp
  gnuplot_run.cpp
  gnuplot_script.cpp
  parallel_for.cpp
  periodic_reporter.cpp
  progress_line.cpp
  run_record.cpp
  run_seed.cpp
  statistics.cpp
  PUBLIC icosa::sim_config nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt Threads::Threads)
