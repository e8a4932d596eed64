# One test binary per library, its files compiled together (unity batches). coordination/ is
# DDS-free, so the cases need no domain of their own and run in parallel (NO_DDS).
function(icosa_add_coordination_test library)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  # The rest (COST, TIMEOUT) as icosa_add_gtest takes it.
  icosa_add_gtest(test_coordination_${library} NO_DDS SOURCES ${ARG_SOURCES}
                  LIBS icosa::coordination_${library} ${ARG_UNPARSED_ARGUMENTS})
  target_compile_definitions(test_coordination_${library} PRIVATE
                             ICOSA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

icosa_add_coordination_test(coevolution SOURCES coevolution/test_coevolution.cpp)
icosa_add_coordination_test(domains SOURCES
  domains/test_bar_problem.cpp domains/test_poi_field.cpp domains/test_poi_layout.cpp)
icosa_add_coordination_test(experiments SOURCES
  experiments/test_aggregation.cpp experiments/test_experiment_file.cpp
  experiments/test_experiment_runner.cpp experiments/test_gnuplot_plot.cpp
  experiments/test_gnuplot_script.cpp experiments/test_parallel_for.cpp
  experiments/test_progress_line.cpp experiments/test_run_seed.cpp
  experiments/test_statistics.cpp)
icosa_add_coordination_test(helm SOURCES
  helm/test_abstract_poi_domain.cpp helm/test_helm_experiments.cpp helm/test_helm_policy.cpp
  helm/test_quadrant_state.cpp helm/test_task_state.cpp helm/test_team_learning.cpp)
icosa_add_coordination_test(learners SOURCES learners/test_sarsa.cpp learners/test_tile_coder.cpp)
icosa_add_coordination_test(locomotion COST 20 SOURCES
  locomotion/openloop/test_openloop_evaluator.cpp locomotion/openloop/test_openloop_experiment.cpp
  locomotion/openloop/test_openloop_player.cpp locomotion/openloop/test_periodic_signal.cpp
  locomotion/openloop/test_policy_analysis.cpp locomotion/test_batch_worlds.cpp
  locomotion/test_team_draws.cpp
  locomotion/flop_roll/test_cross_track.cpp locomotion/flop_roll/test_final_approach.cpp locomotion/flop_roll/test_flop_roll_controller.cpp
  locomotion/flop_roll/test_flop_roll_evaluator.cpp locomotion/flop_roll/test_flop_roll_experiment.cpp
  locomotion/flop_roll/test_flop_roll_policy.cpp locomotion/flop_roll/test_flop_roll_trials.cpp
  locomotion/flop_roll/test_flop_roll_trials_report.cpp locomotion/flop_roll/test_flop_state.cpp
  locomotion/flop_roll/test_model_symmetry.cpp locomotion/flop_roll/test_pooled_flop_policy.cpp)
# The evaluator's test compares its motor work with the trials' energy meter.
target_link_libraries(test_coordination_locomotion PRIVATE icosa::sim_sensors)
icosa_add_coordination_test(rewards SOURCES
  rewards/test_bar_rewards.cpp rewards/test_information_mask.cpp rewards/test_poi_rewards.cpp)
icosa_add_coordination_test(ris SOURCES
  ris/test_bar_ris.cpp ris/test_poi_ris.cpp ris/test_ris_table.cpp)
icosa_add_coordination_test(routing SOURCES
  routing/test_obstacle_map.cpp routing/test_path_planner.cpp routing/test_route_tracker.cpp)
icosa_add_coordination_test(stateless SOURCES
  stateless/test_action_value_learner.cpp stateless/test_stateless_experiments.cpp)
