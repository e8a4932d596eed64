#include "coordination/locomotion/learning_run.hpp"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <optional>
#include <sstream>
#include <type_traits>
#include <vector>

#include "coordination/experiments/gnuplot_run.hpp"
#include "coordination/experiments/gnuplot_script.hpp"
#include "coordination/locomotion/file_kind.hpp"
#include "sim/config/atomic_file.hpp"
#include "sim/config/text_file.hpp"
#include "sim/world/placement.hpp"
#include "sim/world/world_file.hpp"

namespace icosa::coordination::locomotion {
namespace {

using sim::config::ParameterReader;

// A count or seed must not be negative; everything else is read as it is.
template <class T>
void read(ParameterReader& params, const char* key, T& value) {
  if constexpr (std::is_same_v<T, std::size_t> || std::is_same_v<T, std::uint64_t>) {
    value =
        static_cast<T>(params.get_at_least<std::int64_t>(key, static_cast<std::int64_t>(value), 0));
  } else {
    value = params.get(key, value);
  }
}

const char* kCurveHeader = "generation,episodes,best_m,mean_m,infeasible_fraction,best_so_far_m\n";

void write_plot(const std::filesystem::path& dir, const std::string& y_label) {
  experiments::GnuplotScript gp;
  gp.png_terminal(900, 600)
      .output("curve.png")
      .set("datafile separator ','")
      .set("key top left")
      .set_text("xlabel", "episodes")
      .set_text("ylabel", y_label)
      .set_text("y2label", "infeasible fraction")
      .set("y2tics")
      .set("y2range [0:1]")
      .plot({experiments::PlotSeries::file("curve.csv", "using 2:3 skip 1 with lines")
                 .titled("best team of the generation"),
             experiments::PlotSeries::file("curve.csv", "using 2:4 skip 1 with lines")
                 .titled("mean team"),
             experiments::PlotSeries::file("curve.csv", "using 2:5 skip 1 axes x1y2 with lines")
                 .titled("infeasible")});
  experiments::draw_plot({dir / "curve.csv", dir / "curve.gp", dir / "curve.png"}, gp.text());
}

void read_coevolution(ParameterReader& root, LearningExperiment& e) {
  read(root, "teams_per_generation", e.coevolution.teams_per_generation);
  read(root, "population_size", e.coevolution.population_size);
  read(root, "replaced", e.coevolution.replaced);
  read(root, "episodes", e.episodes);
  read(root, "seed", e.coevolution.seed);
  read(root, "threads", e.threads);
  if (const auto field = root.get_field("mutation", "a mapping of gene_rate, step");
      field.defined()) {
    ParameterReader mutation(field);
    read(mutation, "gene_rate", e.coevolution.mutation.gene_rate);
    read(mutation, "step", e.coevolution.mutation.step);
    mutation.reject_unread("mutation");
  }
  if (const auto fitness = root.get_field("fitness", "a fitness assignment name");
      fitness.defined()) {
    try {
      e.coevolution.assignment = coevolution::fitness_assignment_from(fitness.as<std::string>());
    } catch (const std::invalid_argument& error) {
      fitness.fail(error.what());
    }
  }
}

// The episode's times and noise, checked.
void check_episode(const ParameterReader& root, const LearningExperiment& e) {
  auto positive = [&](const char* key, double value) {
    if (!(value > 0.0)) root.field(key).fail(std::string(key) + " must be positive");
  };
  positive("episode_s", e.episode_s);
  positive("control_period_s", e.control_period_s);
  positive("step_s", e.step_s);
  if (e.step_s > 0.0 && e.control_period_s > 0.0) {
    const double steps = e.control_period_s / e.step_s;
    if (std::abs(steps - std::round(steps)) > 1e-9 * steps) {
      root.field("control_period_s")
          .fail("control_period_s must be a whole number of steps (step_s)");
    }
  }
  if (e.episodes == 0) root.field("episodes").fail("episodes must be at least 1");
  if (e.actuation_noise_percent < 0.0 || e.actuation_noise_percent > 300.0) {
    root.field("actuation_noise_percent").fail("actuation_noise_percent must lie in 0-300");
  }
}

// The terrain and the robot (its overrides applied), and the coevolution they imply: one
// agent per muscle, genes within the motor's range.
void read_robot(ParameterReader& root, std::size_t genes, LearningExperiment& e) {
  if (const auto terrain = root.get_field("terrain", "a terrain mapping (as in a world file)");
      terrain.defined()) {
    e.terrain = sim::world::parse_terrain(terrain);
  }
  read(root, "terrain_per_episode", e.terrain_per_episode);
  if (e.terrain_per_episode && !dynamic_cast<const sim::world::HillsTerrain*>(e.terrain.get())) {
    root.field("terrain_per_episode")
        .fail("terrain_per_episode needs a terrain of type hills (without obstacles)");
  }
  e.robot = sim::world::load_model_by_name(e.model);
  if (const auto overrides = root.get_field("model_overrides", "a mapping of model overrides");
      overrides.defined()) {
    sim::model::apply_overrides(e.robot, overrides);
  }
  e.coevolution.agents = e.robot.muscles.size();
  e.coevolution.genes = genes;
  e.coevolution.gene_min = e.robot.motor.min_rest_length_m;
  e.coevolution.gene_max = e.robot.motor.max_rest_length_m;
  try {
    coevolution::validate(e.coevolution);
  } catch (const std::invalid_argument& error) {
    root.fields().fail(error.what());
  }
}

}  // namespace

std::string experiment_kind_of(const std::filesystem::path& file) {
  return kind_of_file(file, "openloop_roll or flop_roll");
}

LearningExperiment read_learning_experiment(const std::filesystem::path& file,
                                            sim::config::ParameterReader& root,
                                            const std::string& kind, std::size_t genes) {
  root.fields().expect_map();
  const sim::config::YamlField kind_field = root.get_field("kind", "a string", kind);
  if (!kind_field.defined() || kind_field.as<std::string>() != kind) {
    kind_field.fail("kind must be " + kind);
  }
  LearningExperiment e;
  e.kind = kind;
  e.source_text = sim::config::read_text_file(file, "experiment file");
  read(root, "model", e.model);
  read(root, "episode_s", e.episode_s);
  read(root, "control_period_s", e.control_period_s);
  read(root, "step_s", e.step_s);
  read(root, "actuation_noise_percent", e.actuation_noise_percent);
  read_coevolution(root, e);
  check_episode(root, e);
  read_robot(root, genes, e);
  return e;
}

BatchEpisodeSetup batch_setup_of(const LearningExperiment& e) {
  BatchEpisodeSetup setup;
  setup.robot = learning_placement(e.robot, *e.terrain);
  setup.terrain = e.terrain;
  if (e.terrain_per_episode) {
    setup.fresh_hills = dynamic_cast<const sim::world::HillsTerrain&>(*e.terrain).spec();
  }
  setup.episode_s = e.episode_s;
  setup.control_period_s = e.control_period_s;
  setup.step_s = e.step_s;
  setup.actuation_noise_percent = e.actuation_noise_percent;
  setup.seed = e.coevolution.seed;
  setup.threads = e.threads;
  setup.batch = e.coevolution.teams_per_generation;
  return setup;
}

namespace {

// The learner of a new run (its file saved) or of the checkpoint it resumes, and its curve.
std::string start_or_resume(const LearningExperiment& e, const LearningOptions& options,
                            std::optional<coevolution::Coevolution>& learner) {
  namespace fs = std::filesystem;
  const fs::path checkpoint = options.out_dir / "checkpoint.json";
  if (!options.resume && fs::exists(checkpoint)) {
    throw sim::config::ConfigError(checkpoint.string() +
                                   ": a run is already here; use --resume to continue it, or "
                                   "another --out");
  }
  if (options.resume && fs::exists(checkpoint)) {
    const auto state = nlohmann::json::parse(sim::config::read_text_file(checkpoint, "checkpoint"));
    if (state.at("experiment").get<std::string>() != e.source_text) {
      throw sim::config::ConfigError(checkpoint.string() +
                                     ": the run here was started from a different experiment file");
    }
    learner.emplace(coevolution::Coevolution::restore(e.coevolution, state.at("coevolution")));
    return state.at("curve").get<std::string>();
  }
  learner.emplace(e.coevolution);
  sim::config::write_file_atomically(options.out_dir / "config.yaml", e.source_text);
  return kCurveHeader;
}

GenerationLine line_of(const coevolution::GenerationResult& r,
                       const coevolution::Coevolution& learner, std::size_t budget,
                       std::pair<std::size_t, std::size_t> counts,
                       std::chrono::steady_clock::time_point started) {
  const auto [episodes, infeasible] = counts;
  GenerationLine line;
  line.generation = r.generation;
  line.episodes = learner.evaluations();
  line.budget = budget;
  line.best_m = r.best_score;
  line.mean_m = r.mean_score;
  line.infeasible_fraction = episodes ? static_cast<double>(infeasible) / episodes : 0.0;
  line.best_so_far_m = r.best_so_far;
  line.elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return line;
}

std::string curve_row(const GenerationLine& line) {
  std::ostringstream row;
  row.precision(10);
  row << line.generation << ',' << line.episodes << ',' << line.best_m << ',' << line.mean_m << ','
      << line.infeasible_fraction << ',' << line.best_so_far_m << '\n';
  return row.str();
}

// Results first, the checkpoint last: a crash in between repeats one generation.
void save_generation(const LearningExperiment& e, const coevolution::Coevolution& learner,
                     const std::string& curve, const PolicyWriter& write_policy,
                     const std::filesystem::path& out_dir) {
  sim::config::write_file_atomically(out_dir / "curve.csv", curve);
  sim::config::write_file_atomically(out_dir / "best_policy.yaml",
                                     write_policy(learner.best_genomes(), learner.best_score()));
  const nlohmann::json state{
      {"experiment", e.source_text}, {"curve", curve}, {"coevolution", learner.save()}};
  sim::config::write_file_atomically(out_dir / "checkpoint.json", state.dump());
}

}  // namespace

LearningReport run_learning(const LearningExperiment& e, TeamRunner& runner,
                            const PolicyWriter& write_policy, const std::string& y_label,
                            const LearningOptions& options) {
  std::optional<coevolution::Coevolution> learner;
  std::string curve = start_or_resume(e, options, learner);
  const auto started = std::chrono::steady_clock::now();
  LearningReport report;
  while (learner->evaluations() < e.episodes) {
    if (options.stop && options.stop->load()) {
      report.interrupted = true;
      break;
    }
    const coevolution::GenerationResult r = learner->step(runner.as_team_evaluator());
    const GenerationLine line = line_of(r, *learner, e.episodes, runner.take_counts(), started);
    curve += curve_row(line);
    save_generation(e, *learner, curve, write_policy, options.out_dir);
    if (options.progress) options.progress(line);
  }
  write_plot(options.out_dir, y_label);
  report.generations = learner->generation();
  report.episodes = learner->evaluations();
  report.best_m = learner->best_score();
  return report;
}

LearningReport run_learning_on(const LearningExperiment& e, const LocalRunnerFactory& make_local,
                               const PolicyWriter& write_policy, const std::string& y_label,
                               const LearningOptions& options) {
  if (options.runner) return run_learning(e, *options.runner, write_policy, y_label, options);
  const std::unique_ptr<TeamRunner> local = make_local();
  return run_learning(e, *local, write_policy, y_label, options);
}

}  // namespace icosa::coordination::locomotion
