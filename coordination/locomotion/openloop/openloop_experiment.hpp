#pragma once

#include <filesystem>

#include "coordination/locomotion/learning_run.hpp"
#include "coordination/locomotion/openloop/openloop_evaluator.hpp"

// `icosa learn roll` for open-loop rolling learned by cooperative coevolution (dissertation
// chapter 4). The file has the keys of every learning experiment (learning_run.hpp) and:
//   kind: openloop_roll
//   complexity: 5                    n, sub-intervals per period (a role's genes)
//   period_s: 4                      t
namespace icosa::coordination::locomotion::openloop {

struct OpenLoopExperiment : LearningExperiment {
  std::size_t complexity = 5;
  double period_s = 4.0;
};

// Reads and checks an experiment file; every problem is a sim::config::ConfigError naming file,
// line and field.
OpenLoopExperiment load_openloop_experiment(const std::filesystem::path& file);

// The evaluation the experiment asks for (every backend scores teams with it).
OpenLoopSetup openloop_setup_of(const OpenLoopExperiment& experiment);

LearningReport run_openloop_experiment(const OpenLoopExperiment& experiment,
                                       const LearningOptions& options);

}  // namespace icosa::coordination::locomotion::openloop
