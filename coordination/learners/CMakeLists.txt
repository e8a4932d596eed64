# Learners for the stateful coordination domains: tile coding and linear SARSA(0).
add_library(icosa_coordination_learners sarsa.cpp tile_coder.cpp)
add_library(icosa::coordination_learners ALIAS icosa_coordination_learners)
target_include_directories(icosa_coordination_learners PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(icosa_coordination_learners PUBLIC nlohmann_json::nlohmann_json)
icosa_strict(icosa_coordination_learners)
