# Multi-robot coordination (dissertation chapter 6): plain C++ libraries, no DDS inside.
# One folder, one library; the components (components/coordinator) wrap them at the edge.
add_subdirectory(domains)
add_subdirectory(rewards)
add_subdirectory(ris)
add_subdirectory(learners)
add_subdirectory(stateless)
add_subdirectory(helm)
add_subdirectory(experiments)
add_subdirectory(coevolution)
add_subdirectory(locomotion)
add_subdirectory(routing)

# Every experiment kind that ships with icosa, registered by name for `icosa learn`.
icosa_add_library(icosa_coordination_builtin
  SOURCES builtin_experiments.cpp
  PUBLIC icosa::coordination_experiments icosa::coordination_stateless icosa::coordination_helm)
