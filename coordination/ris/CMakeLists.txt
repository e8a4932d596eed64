# Reward Interaction Space discovery (Algorithm 4) and its domain adapters.
add_library(icosa_coordination_ris bar_ris.cpp poi_ris.cpp ris_table.cpp)
add_library(icosa::coordination_ris ALIAS icosa_coordination_ris)
target_include_directories(icosa_coordination_ris PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(icosa_coordination_ris PUBLIC icosa::coordination_rewards)
icosa_strict(icosa_coordination_ris)
