# The rolling-robot POI domain of section 6.2.2 on sim::rolling::AbstractWorld, with HELM and
# the flat quadrant-state learner, and the experiment kind "abstract_poi".
icosa_add_library(icosa_coordination_helm SOURCES
  flat_learning.cpp
  flat_policy.cpp
  helm_learning.cpp
  helm_policy.cpp
  policy_file.cpp
  quadrant_state.cpp
  helm_experiments.cpp
  team_learning.cpp
  abstract_poi_domain.cpp
  task_state.cpp
  team_episode.cpp
  PUBLIC icosa::coordination_learners icosa::coordination_domains icosa::coordination_rewards
         icosa::coordination_experiments icosa::sim_abstract icosa::sim_config
         nlohmann_json::nlohmann_json)
