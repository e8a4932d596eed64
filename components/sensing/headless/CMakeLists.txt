# What the state estimator needs without DDS: its setup from a world's sensors, and the senses
# that put it into headless flop-and-roll trials (`icosa sense trials`, docs/results.md).
icosa_add_library(icosa_components_sensing_headless
  SOURCES estimated_senses.cpp estimation_accuracy.cpp estimator_setup.cpp sampled_truth_senses.cpp
          sensing_report.cpp sensing_trials.cpp sensing_variants.cpp
  PUBLIC icosa::components_sensing_estimation icosa::sim_sensors
         icosa::coordination_locomotion
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
