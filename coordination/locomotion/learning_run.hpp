#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "coordination/coevolution/coevolution.hpp"
#include "coordination/locomotion/batch_worlds.hpp"
#include "coordination/locomotion/team_runner.hpp"
#include "sim/config/parameter_reader.hpp"
#include "sim/model/tensegrity_model.hpp"
#include "sim/world/terrain.hpp"
#include "sim/world/world_spec.hpp"

// What every `icosa learn roll` experiment shares (open loop, chapter 4; flop and roll,
// chapter 5): the keys of its file, and the generation loop that writes the run folder and
// checkpoints it. The keys every kind has (all optional but kind; unknown keys are errors):
//   model: superball-openloop        preset name or model file
//   model_overrides: {...}           as in world files (sim::model::apply_overrides); a policy
//                                    learned with them plays only on a robot that has them
//   terrain: {type: hills, ...}     as in world files (default flat); the robot starts on it
//   terrain_per_episode: false       true: every episode on hills of its own (the terrain's
//                                    settings, a seed the team draws; 5.3.4's random hills)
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
namespace icosa::coordination::locomotion {

struct LearningExperiment {
  std::string kind;
  std::string model = "superball-openloop";
  sim::model::TensegrityModel robot;  // the model, overrides applied
  std::shared_ptr<const sim::world::Terrain> terrain = std::make_shared<sim::world::FlatTerrain>();
  bool terrain_per_episode = false;
  double episode_s = 60.0;
  double control_period_s = 0.1;
  double step_s = 0.001;
  double actuation_noise_percent = 0.0;
  coevolution::CoevolutionSpec coevolution;  // agents and bounds come from the model
  std::size_t episodes = 10000;
  unsigned threads = 0;
  std::string source_text;  // the file as read, copied into the run folder
};

// The kind of an experiment file (openloop_roll, flop_roll).
std::string experiment_kind_of(const std::filesystem::path& file);

// Reads the shared keys of `root` (`file` as loaded, of kind `kind`), the model, and sets the
// coevolution's agents (one per muscle), gene bounds (the motor's range) and `genes`, then
// validates; every problem names file, line and field. The caller reads the keys of its kind
// through `root` too, then refuses the rest (root.reject_unread()).
LearningExperiment read_learning_experiment(const std::filesystem::path& file,
                                            sim::config::ParameterReader& root,
                                            const std::string& kind, std::size_t genes);

// The episodes the experiment asks for, from learning_placement (every backend scores teams
// with them).
BatchEpisodeSetup batch_setup_of(const LearningExperiment& experiment);

struct GenerationLine {
  std::size_t generation = 0;
  std::size_t episodes = 0;
  std::size_t budget = 0;
  double best_m = 0.0, mean_m = 0.0, infeasible_fraction = 0.0, best_so_far_m = 0.0;
  double elapsed_s = 0.0;
};

struct LearningOptions {
  std::filesystem::path out_dir;
  bool resume = false;  // continue the checkpoint in out_dir (else it must hold none)
  const std::atomic<bool>* stop = nullptr;  // checked between generations
  std::function<void(const GenerationLine&)> progress;
  TeamRunner* runner = nullptr;  // where teams are scored (null: this process's threads)
};

struct LearningReport {
  std::size_t generations = 0;
  std::size_t episodes = 0;
  double best_m = 0.0;
  bool interrupted = false;
};

// The best team as a policy file's text, given its score.
using PolicyWriter =
    std::function<std::string(const std::vector<coevolution::Genome>& team, double score_m)>;

// Learns until the budget, one generation at a time, scoring on `runner`; writes and
// checkpoints the run folder after every generation (a resumed run continues to the identical
// curve). `y_label` names the score on the curve's plot.
LearningReport run_learning(const LearningExperiment& experiment, TeamRunner& runner,
                            const PolicyWriter& write_policy, const std::string& y_label,
                            const LearningOptions& options);

// The same on options.runner or, when there is none, on the local scorer make_local() makes.
using LocalRunnerFactory = std::function<std::unique_ptr<TeamRunner>()>;
LearningReport run_learning_on(const LearningExperiment& experiment,
                               const LocalRunnerFactory& make_local,
                               const PolicyWriter& write_policy, const std::string& y_label,
                               const LearningOptions& options);

}  // namespace icosa::coordination::locomotion
