// Open-loop learning speed: episodes per wall-second of the batched evaluator of
// `icosa learn roll` (coordination/locomotion/openloop_evaluator.hpp), one generation of
// random teams at a time, on 1 thread and on 2 threads, rounds alternating the two so that
// machine noise hits both alike. MPI ranks: not yet (issue 10). Report: docs/benchmarks.md.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <random>

#include "bench/bench_support.hpp"
#include "coordination/locomotion/openloop_evaluator.hpp"
#include "sim/model/tensegrity_model.hpp"
#include "sim/world/placement.hpp"

namespace icosa::bench {
namespace {

struct Options {
  int rounds = 3;
  std::size_t teams = 50;
  double episode_s = 10.0;
  std::string out;
};

// `teams` random teams of the model's muscles, five preferred lengths each, in its range.
std::vector<std::vector<coevolution::Genome>> random_teams(const sim::TensegrityModel& model,
                                                           std::size_t teams, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const double lo = model.motor.min_rest_length_m, hi = model.motor.max_rest_length_m;
  std::vector<std::vector<coevolution::Genome>> out(teams);
  for (auto& team : out) {
    for (std::size_t m = 0; m < model.muscles.size(); ++m) {
      coevolution::Genome g(5);
      for (double& y : g) y = lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
      team.push_back(g);
    }
  }
  return out;
}

int run(const Options& options) {
  check_out_folder(options.out);
  sim::TensegrityModel model = sim::load_model_preset("superball-openloop");
  const std::size_t face = sim::first_equilateral_face(model);
  const auto teams = random_teams(model, options.teams, 1);
  std::vector<std::vector<const coevolution::Genome*>> genomes;
  for (const auto& team : teams) {
    genomes.emplace_back();
    for (const auto& g : team) genomes.back().push_back(&g);
  }
  std::vector<double> rate[2];
  for (int round = 0; round < options.rounds; ++round) {
    for (unsigned threads : {1u, 2u}) {
      locomotion::OpenLoopSetup setup;
      setup.robot =
          sim::RobotPlacement{model, sim::Vec3{0, 0, 0.7}, sim::face_down_orientation(model, face)};
      setup.episode_s = options.episode_s;
      setup.batch = options.teams;
      setup.threads = threads;
      locomotion::OpenLoopEvaluator evaluator(setup);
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
  if (!options.out.empty()) {
    write_report(options.out, "learning_speed",
                 {{"rounds", options.rounds},
                  {"teams", options.teams},
                  {"episode_s", options.episode_s},
                  {"model", "superball-openloop"}},
                 {{"episodes_per_s_1_thread", one},
                  {"episodes_per_s_2_threads", two},
                  {"ratio_2_to_1", median_of(ratios)}});
  }
  return 0;
}

}  // namespace
}  // namespace icosa::bench

int main(int argc, char** argv) {
  icosa::bench::Options options;
  CLI::App app{
      "Episodes per wall-second of the open-loop learner's batched evaluator, on 1 and "
      "2 threads"};
  app.add_option("--rounds", options.rounds, "rounds (the thread counts alternate in each)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--teams", options.teams, "teams (episodes) per generation")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--episode-s", options.episode_s, "simulated seconds per episode")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--out", options.out, "also write the results to this JSON file");
  CLI11_PARSE(app, argc, argv);
  return icosa::bench::run_guarded([&] { return icosa::bench::run(options); });
}
