#pragma once

#include <filesystem>

#include "coordination/locomotion/flop_roll/flop_roll_evaluator.hpp"
#include "coordination/locomotion/learning_run.hpp"

// `icosa learn roll` for flop and roll (dissertation 5.3): 24 populations of pooled roles (each
// individual two preferred rest lengths, one per canonical state), random teams scored by the
// distance gained toward a goal drawn per episode. The file has the keys of every learning
// experiment (learning_run.hpp) and:
//   kind: flop_roll
//   goal_distance_m: 100             how far away each episode's goal lies
//   actuated_muscles: [0, 5, ...]    optional (all): the muscles with a motor, the others
//                                    passive (underactuated robots, 7.4: SUPERball has 12)
//   energy_budget_kj: 0              > 0: the motor work an episode may spend; over it, its
//                                    gain is scaled by budget / work (speed traded for
//                                    energy: a constrained score)
namespace icosa::coordination::locomotion::flop_roll {

struct FlopRollExperiment : LearningExperiment {
  double goal_distance_m = 100.0;
  std::vector<std::size_t> actuated_muscles;  // empty: all
  double energy_budget_kj = 0.0;
};

// Reads and checks an experiment file; every problem is a sim::config::ConfigError naming file,
// line and field.
FlopRollExperiment load_flop_roll_experiment(const std::filesystem::path& file);

FlopRollSetup flop_roll_setup_of(const FlopRollExperiment& experiment);

LearningReport run_flop_roll_experiment(const FlopRollExperiment& experiment,
                                        const LearningOptions& options);

}  // namespace icosa::coordination::locomotion::flop_roll
