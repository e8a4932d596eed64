# Rewards G, L, D of the coordination domains, computed from full or partial information.
icosa_add_library(icosa_coordination_rewards
  SOURCES bar_rewards.cpp information_mask.cpp poi_rewards.cpp reward_kind.cpp
  PUBLIC icosa::coordination_domains)
