# Rewards G, L, D of the coordination domains, computed from full or partial information.
add_library(icosa_coordination_rewards bar_rewards.cpp information_mask.cpp
                                              poi_rewards.cpp reward_kind.cpp)
add_library(icosa::coordination_rewards ALIAS icosa_coordination_rewards)
target_include_directories(icosa_coordination_rewards PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(icosa_coordination_rewards PUBLIC icosa::coordination_domains)
icosa_strict(icosa_coordination_rewards)
