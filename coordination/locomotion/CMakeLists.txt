# Locomotion learning (dissertation chapters 4-5): open-loop signals, and their evaluation on
# the Simbody world for the coevolution of coordination/coevolution.
add_library(icosa_locomotion STATIC openloop_evaluator.cpp openloop_experiment.cpp openloop_policy.cpp periodic_signal.cpp)
add_library(icosa::locomotion ALIAS icosa_locomotion)
target_include_directories(icosa_locomotion PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(icosa_locomotion PUBLIC icosa::coevolution icosa::sim_world icosa::coordination_experiments)
icosa_strict(icosa_locomotion)
