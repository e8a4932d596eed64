// Open-loop learning speed: episodes per wall-second of the batched evaluator of
// `icosa learn roll` (coordination/locomotion/openloop/openloop_evaluator.hpp), one generation of
// random teams at a time, on 1 thread and on 2 threads; then whole `icosa learn roll` runs of
// the same episodes on local threads and under `mpirun -np 2|3` (rank 0 coordinates), each
// against the 2-thread run of its round. Rounds alternate the variants so that machine noise
// hits all alike. Report: docs/benchmarks.md.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>

#include "bench/bench_support.hpp"
#include "coordination/locomotion/openloop/openloop_evaluator.hpp"
#include "sim/model/tensegrity_model.hpp"
#include "sim/world/placement.hpp"

namespace icosa::bench {
namespace {

struct Options {
  int rounds = 3;
  std::size_t teams = 50;
  double episode_s = 10.0;
  std::size_t generations = 2;  // of the end-to-end runs
  std::string icosa = ICOSA_CLI;
  std::string mpirun = ICOSA_MPIEXEC;
  std::string out;
};

// The experiment file of the end-to-end runs: the chapter 4 learner at `teams` teams a
// generation and `generations` generations of `episode_s` episodes.
std::string experiment_file(const Options& o, const std::filesystem::path& dir) {
  const auto file = dir / "bench_roll.yaml";
  std::ofstream(file) << "kind: openloop_roll\nmodel: superball-openloop\nepisode_s: "
                      << o.episode_s << "\nteams_per_generation: " << o.teams
                      << "\npopulation_size: 10\nreplaced: 5\nepisodes: " << o.teams * o.generations
                      << "\nseed: 1\n";
  return file.string();
}

// Wall seconds of one command (its output discarded); throws when it fails.
double time_command(const std::string& command) {
  const auto start = std::chrono::steady_clock::now();
  if (std::system((command + " > /dev/null 2>&1").c_str()) != 0) {
    throw std::runtime_error("failed: " + command);
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct EndToEnd {
  std::string name;
  std::string command;  // without --out
  std::vector<double> rate, ratio_to_2_threads;
};

// Whole learning runs through the CLI: 1 and 2 local threads, and MPI with 2 and 3 ranks
// (1 and 2 workers of 1 thread each).
std::vector<EndToEnd> end_to_end(const Options& o) {
  const auto dir = std::filesystem::temp_directory_path() / "icosa_bench_learning_speed";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string file = experiment_file(o, dir);
  const std::string learn = o.icosa + " learn roll " + file;
  const std::string mpi = o.mpirun + " --allow-run-as-root --oversubscribe -np ";
  std::vector<EndToEnd> variants{{"local, 1 thread", learn + " --threads 1", {}, {}},
                                 {"local, 2 threads", learn + " --threads 2", {}, {}},
                                 {"MPI, 2 ranks (1 worker)", mpi + "2 " + learn, {}, {}},
                                 {"MPI, 3 ranks (2 workers)", mpi + "3 " + learn, {}, {}}};
  const double episodes = static_cast<double>(o.teams * o.generations);
  for (int round = 0; round < o.rounds; ++round) {
    std::vector<double> wall;
    for (std::size_t v = 0; v < variants.size(); ++v) {
      const auto run_dir = dir / ("r" + std::to_string(round) + "v" + std::to_string(v));
      wall.push_back(time_command(variants[v].command + " --out " + run_dir.string()));
      variants[v].rate.push_back(episodes / wall.back());
      fmt::print(stderr, "[bench] round {}/{}: {}: {:.2f} episodes/s\n", round + 1, o.rounds,
                 variants[v].name, variants[v].rate.back());
    }
    for (std::size_t v = 0; v < variants.size(); ++v) {
      variants[v].ratio_to_2_threads.push_back(wall[1] / wall[v]);
    }
  }
  std::filesystem::remove_all(dir);
  return variants;
}

// `teams` random teams of the model's muscles, five preferred lengths each, in its range.
std::vector<std::vector<coordination::coevolution::Genome>> random_teams(
    const sim::model::TensegrityModel& model, std::size_t teams, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const double lo = model.motor.min_rest_length_m, hi = model.motor.max_rest_length_m;
  std::vector<std::vector<coordination::coevolution::Genome>> out(teams);
  for (auto& team : out) {
    for (std::size_t m = 0; m < model.muscles.size(); ++m) {
      coordination::coevolution::Genome g(5);
      for (double& y : g) y = lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
      team.push_back(g);
    }
  }
  return out;
}

int run(const Options& options) {
  check_out_folder(options.out);
  sim::model::TensegrityModel model = sim::model::load_model_preset("superball-openloop");
  const std::size_t face = sim::world::first_equilateral_face(model);
  const auto teams = random_teams(model, options.teams, 1);
  std::vector<std::vector<const coordination::coevolution::Genome*>> genomes;
  for (const auto& team : teams) {
    genomes.emplace_back();
    for (const auto& g : team) genomes.back().push_back(&g);
  }
  std::vector<double> rate[2];
  for (int round = 0; round < options.rounds; ++round) {
    for (unsigned threads : {1u, 2u}) {
      coordination::locomotion::openloop::OpenLoopSetup setup;
      setup.robot = sim::world::RobotPlacement{model, sim::geometry::Vec3{0, 0, 0.7},
                                               sim::world::face_down_orientation(model, face)};
      setup.episode_s = options.episode_s;
      setup.batch = options.teams;
      setup.threads = threads;
      coordination::locomotion::openloop::OpenLoopEvaluator evaluator(setup);
      const auto start = std::chrono::steady_clock::now();
      evaluator.run(genomes);
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      rate[threads - 1].push_back(static_cast<double>(options.teams) / wall);
      fmt::print(stderr,
                 "[bench] round {}/{}: {} thread(s): {:.2f} episodes/s ({:.0f} robot-s/s)\n",
                 round + 1, options.rounds, threads, options.teams / wall,
                 options.teams * options.episode_s / wall);
    }
  }
  const double one = median_of(rate[0]), two = median_of(rate[1]);
  std::vector<double> ratios;
  for (int r = 0; r < options.rounds; ++r) ratios.push_back(rate[1][r] / rate[0][r]);
  fmt::print(
      "episodes of {:.0f} s per wall-s (medians of {} rounds, {} teams a generation):\n"
      "  1 thread : {:.2f}\n  2 threads: {:.2f}   ({:.2f}x, median of the rounds' ratios)\n",
      options.episode_s, options.rounds, options.teams, one, two, median_of(ratios));
  const auto runs = end_to_end(options);
  fmt::print("whole `icosa learn roll` runs ({} generations), episodes per wall-s:\n",
             options.generations);
  nlohmann::json end_to_end_report = nlohmann::json::array();
  for (const auto& v : runs) {
    fmt::print("  {:<26} {:.2f}   ({:.2f}x the 2-thread run)\n", v.name, median_of(v.rate),
               median_of(v.ratio_to_2_threads));
    end_to_end_report.push_back({{"variant", v.name},
                                 {"episodes_per_s", median_of(v.rate)},
                                 {"ratio_to_2_threads", median_of(v.ratio_to_2_threads)}});
  }
  if (!options.out.empty()) {
    write_report(options.out, "learning_speed",
                 {{"rounds", options.rounds},
                  {"teams", options.teams},
                  {"episode_s", options.episode_s},
                  {"model", "superball-openloop"}},
                 {{"episodes_per_s_1_thread", one},
                  {"episodes_per_s_2_threads", two},
                  {"ratio_2_to_1", median_of(ratios)},
                  {"end_to_end", end_to_end_report}});
  }
  return 0;
}

}  // namespace
}  // namespace icosa::bench

int main(int argc, char** argv) {
  icosa::bench::Options options;
  CLI::App app{
      "Episodes per wall-second of the open-loop learner's batched evaluator, on 1 and "
      "2 threads, and of whole icosa learn roll runs on local threads and MPI ranks"};
  app.add_option("--rounds", options.rounds, "rounds (the thread counts alternate in each)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--teams", options.teams, "teams (episodes) per generation")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--episode-s", options.episode_s, "simulated seconds per episode")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--generations", options.generations,
                 "generations of each whole learning run (local threads, MPI ranks)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--icosa", options.icosa, "the icosa executable")->capture_default_str();
  app.add_option("--mpirun", options.mpirun, "Open MPI's launcher")->capture_default_str();
  app.add_option("--out", options.out, "also write the results to this JSON file");
  CLI11_PARSE(app, argc, argv);
  return icosa::bench::run_guarded([&] { return icosa::bench::run(options); });
}
