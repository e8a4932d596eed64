// A short flop-and-roll learning run (real Simbody, random goal directions) improves: the
// mean team gains more toward its goal at the end than at the start, and the best pool,
// played headless toward goals it never saw, rolls toward them.
#include "coordination/locomotion/flop_roll/flop_roll_experiment.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "coordination/locomotion/flop_roll/flop_roll_playback.hpp"
#include "sim/world/world.hpp"

namespace icosa::coordination::locomotion::flop_roll {
namespace {

std::vector<std::vector<double>> rows_of(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

TEST(FlopRollExperiment, AShortRunLearnsToRollTowardItsGoal) {
  const auto e = load_flop_roll_experiment(std::string(ICOSA_SOURCE_DIR) +
                                           "/config/experiments/quick/flop_roll.yaml");
  EXPECT_EQ(e.coevolution.genes, 2u) << "one length per canonical state";
  EXPECT_EQ(e.coevolution.agents, 24u);
  const auto out =
      std::filesystem::temp_directory_path() / ("icosa_flop_learn_" + std::to_string(::getpid()));
  std::filesystem::remove_all(out);
  LearningOptions options;
  options.out_dir = out;
  const LearningReport report = run_flop_roll_experiment(e, options);
  ASSERT_EQ(report.generations, 8u);
  const auto rows = rows_of(out / "curve.csv");
  ASSERT_EQ(rows.size(), 8u);
  const double first_mean = rows.front()[3], last_mean = rows.back()[3];
  EXPECT_GT(last_mean, first_mean + 1.0)
      << "the mean team gains toward its goal: " << first_mean << " m then " << last_mean << " m";

  // The best pool toward goals in three directions it was not scored on, 20 m away.
  const FlopRollPolicy best = load_flop_roll_policy(out / "best_policy.yaml");
  const auto pool = std::make_shared<PooledFlopPolicy>(e.robot, best.lengths);
  sim::world::WorldSpec spec;
  spec.robots.assign(3, learning_placement(e.robot));
  spec.robots_collide = false;
  sim::world::World world(spec);
  std::vector<FlopRollRobot> robots;
  for (const double degrees : {20.0, 140.0, 260.0}) {
    const double a = degrees * std::numbers::pi / 180.0;
    robots.push_back({pool,
                      {{{{20 * std::cos(a), 20 * std::sin(a), 0}, std::nullopt}}, 0.0},
                      0xFFFFFFu,
                      nullptr});
  }
  const auto results = play_flop_roll(world, robots, 20000, best.control_period_s);
  for (std::size_t r = 0; r < 3; ++r) {
    EXPECT_GT(results[r].outcome.score_m, 1.0) << "direction " << r;
    EXPECT_GT(results[r].faces_entered, 3u) << "it flops from face to face";
  }
  std::filesystem::remove_all(out);
}

TEST(FlopRollExperiment, MistakesNameTheirField) {
  const auto file = std::filesystem::temp_directory_path() /
                    ("icosa_flop_exp_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(file) << "kind: flop_roll\ncomplexity: 5\n";
  try {
    load_flop_roll_experiment(file);
    ADD_FAILURE() << "complexity is not a flop_roll key";
  } catch (const sim::config::ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("complexity"), std::string::npos) << error.what();
  }
  std::ofstream(file) << "kind: flop_roll\ngoal_distance_m: -3\n";
  EXPECT_THROW(load_flop_roll_experiment(file), sim::config::ConfigError);
  std::ofstream(file) << "kind: flop_roll\nenergy_budget_kj: -1\n";
  EXPECT_THROW(load_flop_roll_experiment(file), sim::config::ConfigError);
  std::ofstream(file) << "kind: flop_roll\nenergy_budget_kj: 6\n";
  EXPECT_EQ(load_flop_roll_experiment(file).energy_budget_kj, 6.0);
  std::ofstream(file) << "kind: flop_roll\nterrain_per_episode: true\n";
  try {
    load_flop_roll_experiment(file);
    ADD_FAILURE() << "fresh terrain needs hills";
  } catch (const sim::config::ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("terrain_per_episode needs a terrain of type hills"),
              std::string::npos)
        << error.what();
    EXPECT_NE(std::string(error.what()).find(":2"), std::string::npos) << "its line";
  }
  std::ofstream(file) << "kind: openloop_roll\n";
  EXPECT_THROW(load_flop_roll_experiment(file), sim::config::ConfigError);
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace icosa::coordination::locomotion::flop_roll
