#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>

#include "coordination/coevolution/coevolution.hpp"
#include "coordination/locomotion/openloop_evaluator.hpp"
#include "sim/model/tensegrity_model.hpp"

// `icosa learn roll`: open-loop rolling learned by cooperative coevolution (dissertation
// chapter 4), from an experiment file, into a run folder that is checkpointed every
// generation. The file (every key optional but kind; unknown keys are errors):
//   kind: openloop_roll
//   model: superball-openloop        preset name or model file
//   model_overrides: {...}           as in world files (sim::apply_overrides); a policy
//                                    learned with them plays only on a robot that has them
//   complexity: 5                    n, sub-intervals per period
//   period_s: 4                      t
//   episode_s: 60
//   control_period_s: 0.1
//   step_s: 0.001
//   actuation_noise_percent: 0
//   teams_per_generation: 50
//   population_size: 10
//   replaced: 5                      k: worst k replaced by mutated copies of the best k
//   mutation: {gene_rate: 0.2, step: 0.1}
//   fitness: historical_average      | standard | lenient | hall_of_fame
//   episodes: 10000                  budget (stops after the generation that reaches it)
//   seed: 1
//   threads: 0                       0: all cores
// Run folder: config.yaml (the file as used), curve.csv
// (generation,episodes,best_m,mean_m,infeasible_fraction,best_so_far_m), best_policy.yaml,
// checkpoint.json, curve.gp/.png (gnuplot, when installed).
namespace icosa::locomotion {

struct OpenLoopExperiment {
  std::string model = "superball-openloop";
  sim::TensegrityModel robot;  // the model, overrides applied
  std::size_t complexity = 5;
  double period_s = 4.0;
  double episode_s = 60.0;
  double control_period_s = 0.1;
  double step_s = 0.001;
  double actuation_noise_percent = 0.0;
  coevolution::CoevolutionSpec coevolution;  // agents, genes and bounds come from the model
  std::size_t episodes = 10000;
  unsigned threads = 0;
  std::string source_text;  // the file as read, copied into the run folder
};

// Reads and checks an experiment file; every problem is a config::ConfigError naming file,
// line and field.
OpenLoopExperiment load_openloop_experiment(const std::filesystem::path& file);

struct GenerationLine {
  std::size_t generation = 0;
  std::size_t episodes = 0;
  std::size_t budget = 0;
  double best_m = 0.0, mean_m = 0.0, infeasible_fraction = 0.0, best_so_far_m = 0.0;
  double elapsed_s = 0.0;
};

struct RunOptions {
  std::filesystem::path out_dir;
  bool resume = false;  // continue the checkpoint in out_dir (else it must hold none)
  const std::atomic<bool>* stop = nullptr;  // checked between generations
  std::function<void(const GenerationLine&)> progress;
  TeamRunner* runner = nullptr;  // where teams are scored (null: this process's threads)
};

struct RunReport {
  std::size_t generations = 0;
  std::size_t episodes = 0;
  double best_m = 0.0;
  bool interrupted = false;
};

// Where every episode starts: centre 0.7 m above flat ground, on the model's first
// equilateral face (config/worlds/roll_openloop.yaml is the same as a world file).
sim::RobotPlacement learning_placement(const sim::TensegrityModel& model);

// The evaluation the experiment asks for (every backend scores teams with it).
OpenLoopSetup openloop_setup_of(const OpenLoopExperiment& experiment);

RunReport run_openloop_experiment(const OpenLoopExperiment& experiment, const RunOptions& options);

}  // namespace icosa::locomotion
