# Locomotion learning (dissertation chapters 4-5): open-loop signals and flop and roll, and
# their evaluation on the Simbody world for the coevolution of coordination/coevolution.
icosa_add_library(icosa_coordination_locomotion SOURCES batch_worlds.cpp flop_roll/cross_track.cpp flop_roll/final_approach.cpp flop_roll/flop_roll_controller.cpp flop_roll/flop_roll_driver.cpp flop_roll/flop_roll_evaluator.cpp
  flop_roll/flop_roll_experiment.cpp flop_roll/flop_roll_playback.cpp flop_roll/flop_roll_policy.cpp flop_roll/flop_state.cpp
  learning_run.cpp flop_roll/model_symmetry.cpp openloop/openloop_evaluator.cpp openloop/openloop_experiment.cpp
  openloop/openloop_playback.cpp openloop/openloop_player.cpp openloop/openloop_policy.cpp openloop/periodic_signal.cpp physical_checks.cpp
  file_kind.cpp flop_roll/flop_roll_trials.cpp flop_roll/flop_roll_trials_report.cpp openloop/policy_analysis.cpp flop_roll/pooled_flop_policy.cpp team_draws.cpp team_runner.cpp
  PUBLIC icosa::coordination_coevolution icosa::sim_world icosa::coordination_experiments
  PRIVATE icosa::sim_sensors)

# The MPI evaluation backend, apart so that only what runs under mpirun links Open MPI.
icosa_add_library(icosa_coordination_locomotion_mpi
  SOURCES mpi_team_runner.cpp
  PUBLIC icosa::coordination_locomotion
  PRIVATE MPI::MPI_CXX)
