# Locomotion learning (dissertation chapters 4-5): open-loop signals, and their evaluation on
# the Simbody world for the coevolution of coordination/coevolution.
add_library(icosa_locomotion STATIC flop_state.cpp model_symmetry.cpp pooled_flop_policy.cpp openloop_evaluator.cpp openloop_experiment.cpp openloop_playback.cpp openloop_player.cpp
  openloop_policy.cpp periodic_signal.cpp policy_analysis.cpp team_runner.cpp)
add_library(icosa::locomotion ALIAS icosa_locomotion)
target_include_directories(icosa_locomotion PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(icosa_locomotion PUBLIC icosa::coevolution icosa::sim_world icosa::coordination_experiments)
icosa_strict(icosa_locomotion)

# The MPI evaluation backend, apart so that only what runs under mpirun links Open MPI.
add_library(icosa_locomotion_mpi STATIC mpi_team_runner.cpp)
add_library(icosa::locomotion_mpi ALIAS icosa_locomotion_mpi)
target_link_libraries(icosa_locomotion_mpi PUBLIC icosa::locomotion PRIVATE MPI::MPI_CXX)
icosa_strict(icosa_locomotion_mpi)
