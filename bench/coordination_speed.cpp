// Learning speed of the rolling-robot POI domain (section 6.2.2) in agent-steps per second
// (one robot's state, action choice, move and SARSA update): HELM with task-specific D on the
// 24 robots / 24 POIs concentrated setting of config/experiments/table6_2/concentrated_24x24.yaml,
// against the flat quadrant-state learner with D on the same setting as the baseline. Rounds
// alternate the two learners so that machine noise hits both alike; one thread.
// Results and method: docs/benchmarks.md.

#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "bench/bench_support.hpp"
#include "coordination/helm/team_learning.hpp"

namespace icosa::bench {
namespace {

using SteadyClock = std::chrono::steady_clock;
using coordination::helm::AbstractPoiSpec;

struct Options {
  int episodes = 20;  // learning episodes per round and learner
  int rounds = 5;
  int warmup = 5;  // unmeasured learning episodes per learner before the first round
  std::string out;
};

AbstractPoiSpec bench_spec() {
  AbstractPoiSpec spec;  // as config/experiments/table6_2/concentrated_24x24.yaml
  spec.width = spec.height = 200.0;
  spec.robots = 24;
  spec.pois = 24;
  spec.layout = coordination::domains::PoiLayout::concentrated;
  spec.beta = 10.0;
  spec.density_radius = 10.0;
  return spec;
}

struct Learner {
  std::string name;
  coordination::helm::LearningTeam team;
  std::mt19937_64 rng;
  std::vector<double> rates;  // agent-steps per second, one per round
};

int run(const Options& options) {
  check_out_folder(options.out);
  const AbstractPoiSpec spec = bench_spec();
  coordination::helm::AbstractPoiDomain domain(spec,
                                               coordination::helm::make_abstract_pois(spec, 1));
  const coordination::learners::SarsaParams sarsa{0.02, 0.95, 0.1, 0.0};
  std::vector<Learner> learners;
  learners.push_back({"helm-D",
                      coordination::helm::LearningTeam(
                          spec, coordination::helm::team_variant_from_string("helm-D"), sarsa),
                      std::mt19937_64(1),
                      {}});
  coordination::learners::SarsaParams flat = sarsa;
  flat.alpha = 0.1;
  learners.push_back({"flat-D",
                      coordination::helm::LearningTeam(
                          spec, coordination::helm::team_variant_from_string("flat-D"), flat),
                      std::mt19937_64(2),
                      {}});
  const double steps_per_episode = static_cast<double>(spec.steps * spec.robots);
  fmt::print(stderr, "[bench] {} robots, {} POIs, {} x {} m, {} steps per episode\n", spec.robots,
             spec.pois, spec.width, spec.height, spec.steps);
  for (auto& l : learners) {
    for (int e = 0; e < options.warmup; ++e) l.team.episode(domain, l.rng, true);
  }
  const auto started = SteadyClock::now();
  for (int round = 0; round < options.rounds; ++round) {
    // Alternate which learner goes first.
    for (std::size_t k = 0; k < learners.size(); ++k) {
      Learner& l = learners[(k + static_cast<std::size_t>(round)) % learners.size()];
      const auto t0 = SteadyClock::now();
      for (int e = 0; e < options.episodes; ++e) l.team.episode(domain, l.rng, true);
      const double s = std::chrono::duration<double>(SteadyClock::now() - t0).count();
      l.rates.push_back(steps_per_episode * options.episodes / s);
    }
    fmt::print(stderr, "[bench] round {}/{}: helm-D {:.3g}, flat-D {:.3g} agent-steps/s\n",
               round + 1, options.rounds, learners[0].rates.back(), learners[1].rates.back());
  }
  const double measure_s = std::chrono::duration<double>(SteadyClock::now() - started).count();

  nlohmann::json results = nlohmann::json::object();
  fmt::print("Rolling POI learning, 24 robots / 24 POIs concentrated, one thread\n");
  fmt::print("{:<8} {:>16} {:>12} {:>12}\n", "learner", "agent_steps_s", "min", "max");
  for (const auto& l : learners) {
    const Summary rates = summarize(l.rates);
    fmt::print("{:<8} {:>16.4g} {:>12.4g} {:>12.4g}\n", l.name, rates.median, rates.min, rates.max);
    results[l.name] = {{"agent_steps_per_s_median", rates.median}, {"per_round", l.rates}};
  }
  const double ratio = median_of(learners[0].rates) / median_of(learners[1].rates);
  fmt::print("ratio helm-D / flat-D (agent-steps/s, medians): {:.3f}\n", ratio);
  results["ratio_helm_over_flat"] = ratio;
  fmt::print(stderr, "[bench] measured in {:.1f} s\n", measure_s);

  if (!options.out.empty()) {
    const nlohmann::json report_config = {{"robots", spec.robots},
                                          {"pois", spec.pois},
                                          {"layout", "concentrated"},
                                          {"width_m", spec.width},
                                          {"height_m", spec.height},
                                          {"steps_per_episode", spec.steps},
                                          {"episodes_per_round", options.episodes},
                                          {"rounds", options.rounds},
                                          {"warmup_episodes", options.warmup}};
    write_report(options.out, "coordination_speed", report_config,
                 {{"measure_s", measure_s}, {"results", results}});
  }
  return 0;
}

}  // namespace
}  // namespace icosa::bench

int main(int argc, char** argv) {
  using namespace icosa::bench;
  Options options;
  CLI::App app{
      "Learning speed in agent-steps per second of HELM with task-specific difference rewards "
      "against the flat quadrant-state learner (the baseline), 24 robots and 24 POIs, one "
      "thread."};
  app.add_option("--episodes", options.episodes, "Learning episodes per round and learner")
      ->check(CLI::Range(1, std::numeric_limits<int>::max()))
      ->capture_default_str();
  app.add_option("--rounds", options.rounds, "Measured rounds (learners alternate)")
      ->check(CLI::Range(1, std::numeric_limits<int>::max()))
      ->capture_default_str();
  app.add_option("--warmup", options.warmup, "Unmeasured learning episodes per learner")
      ->check(CLI::Range(0, std::numeric_limits<int>::max()))
      ->capture_default_str();
  app.add_option("--out", options.out, "Write the results as JSON to this file");
  CLI11_PARSE(app, argc, argv);
  return run_guarded([&] { return run(options); });
}
