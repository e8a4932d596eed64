# Experiment files and their runner (`icosa learn coordinate`): kinds registry, parallel
# resumable runs, mean/standard-error aggregation, CSV/JSON outputs and gnuplot figures.
add_library(icosa_coordination_experiments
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
  statistics.cpp)
add_library(icosa::coordination_experiments ALIAS icosa_coordination_experiments)
target_include_directories(icosa_coordination_experiments PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(icosa_coordination_experiments
  PUBLIC icosa::config nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt Threads::Threads)
icosa_strict(icosa_coordination_experiments)
