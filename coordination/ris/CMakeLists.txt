# Reward Interaction Space discovery (Algorithm 4) and its domain adapters.
icosa_add_library(icosa_coordination_ris
  SOURCES bar_ris.cpp poi_ris.cpp ris_table.cpp
  PUBLIC icosa::coordination_rewards)
