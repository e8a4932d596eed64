#include "coordination/locomotion/openloop_experiment.hpp"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <memory>
#include <sstream>
#include <type_traits>

#include "coordination/experiments/gnuplot_plot.hpp"
#include "coordination/locomotion/openloop_policy.hpp"
#include "sim/config/atomic_file.hpp"
#include "sim/config/yaml_field.hpp"
#include "sim/world/placement.hpp"
#include "sim/world/world_file.hpp"

namespace icosa::locomotion {
namespace {

template <class T>
void read(const config::YamlField& root, const char* key, T& value) {
  const config::YamlField field = root.child(key);
  if (!field.defined()) return;
  if constexpr (std::is_same_v<T, std::size_t> || std::is_same_v<T, std::uint64_t>) {
    const auto count = field.as<std::int64_t>();
    if (count < 0) field.fail(std::string(key) + " must not be negative");
    value = static_cast<T>(count);
  } else {
    value = field.as<T>();
  }
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string policy_yaml(const OpenLoopExperiment& e, const std::vector<coevolution::Genome>& team,
                        double score) {
  OpenLoopPolicy policy;
  policy.model = e.model;
  policy.period_s = e.period_s;
  policy.control_period_s = e.control_period_s;
  policy.episode_score_m = score;
  for (const auto& genome : team) policy.signals.push_back(PeriodicSignal{e.period_s, genome, 0.0});
  return policy_text(policy);
}

const char* kCurveHeader = "generation,episodes,best_m,mean_m,infeasible_fraction,best_so_far_m\n";

void write_plot(const std::filesystem::path& dir) {
  const auto gnuplot = coordination::find_gnuplot();
  coordination::PlotFiles files{dir / "curve.csv", dir / "curve.gp", dir / "curve.png"};
  std::ostringstream gp;
  gp << "set terminal pngcairo size 900,600\nset output 'curve.png'\nset datafile separator ','\n"
        "set key top left\nset xlabel 'episodes'\nset ylabel 'distance in one episode (m)'\n"
        "set y2label 'infeasible fraction'\nset y2tics\nset y2range [0:1]\n"
        "plot 'curve.csv' using 2:3 skip 1 with lines title 'best team of the generation', \\\n"
        "     'curve.csv' using 2:4 skip 1 with lines title 'mean team', \\\n"
        "     'curve.csv' using 2:5 skip 1 axes x1y2 with lines title 'infeasible'\n";
  config::write_file_atomically(files.script, gp.str());
  if (gnuplot) coordination::run_gnuplot(*gnuplot, files);
}

}  // namespace

sim::RobotPlacement learning_placement(const sim::TensegrityModel& model) {
  return sim::RobotPlacement{model, sim::Vec3{0.0, 0.0, 0.7},
                             sim::face_down_orientation(model, sim::first_equilateral_face(model))};
}

OpenLoopExperiment load_openloop_experiment(const std::filesystem::path& file) {
  const config::YamlField root = config::YamlField::load_file(file);
  root.expect_map();
  root.expect_keys({"kind", "model", "complexity", "period_s", "episode_s", "control_period_s",
                    "step_s", "actuation_noise_percent", "teams_per_generation", "population_size",
                    "replaced", "mutation", "fitness", "episodes", "seed", "threads",
                    "model_overrides"});
  const config::YamlField kind = root.child("kind");
  if (!kind.defined() || kind.as<std::string>() != "openloop_roll") {
    kind.fail("kind must be openloop_roll");
  }
  OpenLoopExperiment e;
  e.source_text = read_text(file);
  read(root, "model", e.model);
  read(root, "complexity", e.complexity);
  read(root, "period_s", e.period_s);
  read(root, "episode_s", e.episode_s);
  read(root, "control_period_s", e.control_period_s);
  read(root, "step_s", e.step_s);
  read(root, "actuation_noise_percent", e.actuation_noise_percent);
  read(root, "teams_per_generation", e.coevolution.teams_per_generation);
  read(root, "population_size", e.coevolution.population_size);
  read(root, "replaced", e.coevolution.replaced);
  read(root, "episodes", e.episodes);
  read(root, "seed", e.coevolution.seed);
  read(root, "threads", e.threads);
  if (const auto mutation = root.child("mutation"); mutation.defined()) {
    mutation.expect_keys({"gene_rate", "step"});
    read(mutation, "gene_rate", e.coevolution.mutation.gene_rate);
    read(mutation, "step", e.coevolution.mutation.step);
  }
  if (const auto fitness = root.child("fitness"); fitness.defined()) {
    try {
      e.coevolution.assignment = coevolution::fitness_assignment_from(fitness.as<std::string>());
    } catch (const std::invalid_argument& error) {
      fitness.fail(error.what());
    }
  }
  auto positive = [&](const char* key, double value) {
    if (!(value > 0.0)) root.child(key).fail(std::string(key) + " must be positive");
  };
  positive("period_s", e.period_s);
  positive("episode_s", e.episode_s);
  positive("control_period_s", e.control_period_s);
  positive("step_s", e.step_s);
  if (e.step_s > 0.0 && e.control_period_s > 0.0) {
    const double steps = e.control_period_s / e.step_s;
    if (std::abs(steps - std::round(steps)) > 1e-9 * steps) {
      root.child("control_period_s")
          .fail("control_period_s must be a whole number of steps (step_s)");
    }
  }
  if (e.complexity == 0) root.child("complexity").fail("complexity must be at least 1");
  if (e.episodes == 0) root.child("episodes").fail("episodes must be at least 1");
  if (e.actuation_noise_percent < 0.0 || e.actuation_noise_percent > 300.0) {
    root.child("actuation_noise_percent").fail("actuation_noise_percent must lie in 0-300");
  }
  e.robot = sim::load_model_by_name(e.model);
  if (const auto overrides = root.child("model_overrides"); overrides.defined()) {
    sim::apply_overrides(e.robot, overrides);
  }
  const sim::TensegrityModel& model = e.robot;
  e.coevolution.agents = model.muscles.size();
  e.coevolution.genes = e.complexity;
  e.coevolution.gene_min = model.motor.min_rest_length_m;
  e.coevolution.gene_max = model.motor.max_rest_length_m;
  try {
    coevolution::validate(e.coevolution);
  } catch (const std::invalid_argument& error) {
    root.fail(error.what());
  }
  return e;
}

OpenLoopSetup openloop_setup_of(const OpenLoopExperiment& e) {
  OpenLoopSetup setup;
  setup.robot = learning_placement(e.robot);
  setup.period_s = e.period_s;
  setup.episode_s = e.episode_s;
  setup.control_period_s = e.control_period_s;
  setup.step_s = e.step_s;
  setup.actuation_noise_percent = e.actuation_noise_percent;
  setup.seed = e.coevolution.seed;
  setup.threads = e.threads;
  setup.batch = e.coevolution.teams_per_generation;
  return setup;
}

RunReport run_openloop_experiment(const OpenLoopExperiment& e, const RunOptions& options) {
  namespace fs = std::filesystem;
  const fs::path checkpoint = options.out_dir / "checkpoint.json";
  if (!options.resume && fs::exists(checkpoint)) {
    throw config::ConfigError(checkpoint.string() +
                              ": a run is already here; use --resume to continue it, or "
                              "another --out");
  }
  std::unique_ptr<OpenLoopEvaluator> local;
  if (!options.runner) local = std::make_unique<OpenLoopEvaluator>(openloop_setup_of(e));
  TeamRunner& evaluator = options.runner ? *options.runner : *local;

  std::string curve = kCurveHeader;
  std::optional<coevolution::Coevolution> learner;
  if (options.resume && fs::exists(checkpoint)) {
    const auto state = nlohmann::json::parse(read_text(checkpoint));
    if (state.at("experiment").get<std::string>() != e.source_text) {
      throw config::ConfigError(checkpoint.string() +
                                ": the run here was started from a different experiment file");
    }
    learner.emplace(coevolution::Coevolution::restore(e.coevolution, state.at("coevolution")));
    curve = state.at("curve").get<std::string>();
  } else {
    learner.emplace(e.coevolution);
    config::write_file_atomically(options.out_dir / "config.yaml", e.source_text);
  }
  const auto started = std::chrono::steady_clock::now();
  RunReport report;
  while (learner->evaluations() < e.episodes) {
    if (options.stop && options.stop->load()) {
      report.interrupted = true;
      break;
    }
    const coevolution::GenerationResult r = learner->step(evaluator.as_team_evaluator());
    const auto [episodes, infeasible] = evaluator.take_counts();
    GenerationLine line;
    line.generation = r.generation;
    line.episodes = learner->evaluations();
    line.budget = e.episodes;
    line.best_m = r.best_score;
    line.mean_m = r.mean_score;
    line.infeasible_fraction = episodes ? static_cast<double>(infeasible) / episodes : 0.0;
    line.best_so_far_m = r.best_so_far;
    line.elapsed_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::ostringstream row;
    row.precision(10);
    row << line.generation << ',' << line.episodes << ',' << line.best_m << ',' << line.mean_m
        << ',' << line.infeasible_fraction << ',' << line.best_so_far_m << '\n';
    curve += row.str();
    // Results first, the checkpoint last: a crash in between repeats one generation.
    config::write_file_atomically(options.out_dir / "curve.csv", curve);
    config::write_file_atomically(options.out_dir / "best_policy.yaml",
                                  policy_yaml(e, learner->best_genomes(), learner->best_score()));
    const nlohmann::json state{
        {"experiment", e.source_text}, {"curve", curve}, {"coevolution", learner->save()}};
    config::write_file_atomically(checkpoint, state.dump());
    if (options.progress) options.progress(line);
  }
  write_plot(options.out_dir);
  report.generations = learner->generation();
  report.episodes = learner->evaluations();
  report.best_m = learner->best_score();
  return report;
}

}  // namespace icosa::locomotion
