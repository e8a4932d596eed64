# Stateless and top-layer learners and the RIS experiment kinds (Figures 6.3, 6.5, 6.6).
add_library(icosa_coordination_stateless
  abstract_experiment.cpp
  action_value_learner.cpp
  bar_experiment.cpp
  poi_setup.cpp
  ris_experiment.cpp
  stateless_experiments.cpp
  stateless_params.cpp
  stochastic_experiment.cpp)
add_library(icosa::coordination_stateless ALIAS icosa_coordination_stateless)
target_include_directories(icosa_coordination_stateless PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(icosa_coordination_stateless
  PUBLIC icosa::coordination_ris icosa::coordination_learners icosa::coordination_experiments
  PRIVATE fmt::fmt)
icosa_strict(icosa_coordination_stateless)
