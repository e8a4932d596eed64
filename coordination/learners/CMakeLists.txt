# Learners for the stateful coordination domains: tile coding and linear SARSA(0).
icosa_add_library(icosa_coordination_learners
  SOURCES sarsa.cpp tile_coder.cpp
  PUBLIC nlohmann_json::nlohmann_json)
