# Stateless and top-layer learners and the RIS experiment kinds (Figures 6.3, 6.5, 6.6).
icosa_add_library(icosa_coordination_stateless SOURCES
  abstract_experiment.cpp
  action_value_learner.cpp
  bar_experiment.cpp
  poi_setup.cpp
  ris_experiment.cpp
  stateless_experiments.cpp
  stateless_params.cpp
  stochastic_experiment.cpp
  PUBLIC icosa::coordination_ris icosa::coordination_learners icosa::coordination_experiments
  PRIVATE fmt::fmt)
