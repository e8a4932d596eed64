// The headless episode API: deterministic, and parallel runs equal serial ones.
#include "sim/world/episode.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "sim/world/world_file.hpp"
#include "tests/sim/world/flop_roller.hpp"
#include "tests/sim/world/world_fixtures.hpp"

namespace icosa::sim {
namespace {

// Muscle i follows a square wave of period `period_s`, phase-shifted by i.
Controller square_wave(double period_s) {
  return [period_s](const RobotReading& now, std::vector<double>& targets, std::uint32_t& mask) {
    for (std::size_t i = 0; i < targets.size(); ++i) {
      const double phase = std::fmod(now.time_s / period_s + i / 24.0, 1.0);
      targets[i] = phase < 0.5 ? 0.75 : 0.95;
    }
    mask = 0xFFFFFFu;
  };
}

EpisodeSpec short_episode() {
  EpisodeSpec spec;
  spec.duration_s = 1.5;
  spec.control_period_s = 0.05;
  spec.goal_m = Vec3{5.0, 0.0, 0.0};
  return spec;
}

TEST(Episode, SameControllerSameResult) {
  World world(testing::single_robot_world(testing::superball(20.0), 0.7));
  const EpisodeResult a = run_episode(world, square_wave(1.0), short_episode());
  const EpisodeResult b = run_episode(world, square_wave(1.0), short_episode());
  EXPECT_EQ(a.distance_m, b.distance_m);
  EXPECT_EQ(a.trajectory.size(), b.trajectory.size());
  EXPECT_GT(a.distance_m, 0.0) << "the robot moved";
  EXPECT_NEAR(a.trajectory.back().time_s, 1.5, 1e-9);
  EXPECT_FALSE(a.trajectory.empty());
}

TEST(Episode, ParallelRunsEqualSerialRuns) {
  const WorldSpec spec = testing::single_robot_world(testing::superball(20.0), 0.7);
  std::vector<Controller> controllers;
  for (const double period : {0.6, 0.9, 1.2, 1.5}) controllers.push_back(square_wave(period));
  const auto serial = run_episodes(spec, controllers, short_episode(), 1);
  const auto parallel = run_episodes(spec, controllers, short_episode(), 2);
  ASSERT_EQ(serial.size(), 4u);
  for (std::size_t i = 0; i < serial.size(); ++i) {
    EXPECT_EQ(serial[i].distance_m, parallel[i].distance_m) << i;
    EXPECT_EQ(serial[i].distance_toward_goal_m, parallel[i].distance_toward_goal_m) << i;
  }
  EXPECT_NE(serial[0].distance_m, serial[3].distance_m) << "different controllers differ";
}

// The step size is a numerical choice, not physics: a rolling episode (30 s of
// flop and roll toward +x, tests/sim/world/flop_roller.hpp) ends within 5 % of the
// same distance at 1 ms and at 0.5 ms (measured: 7.26 and 7.48 m; 7.35 at 0.25 ms).
TEST(Episode, ARollingEpisodeEndsAtTheSameDistanceAtHalfTheStep) {
  const TensegrityModel model = testing::superball_preset();
  const auto table = testing::load_flop_table(std::string(ICOSA_SOURCE_DIR) +
                                              "/tests/sim/world/fixtures/flops_superball.txt");
  EpisodeSpec spec;
  spec.duration_s = 30.0;
  std::vector<EpisodeResult> results;
  std::vector<std::set<int>> faces(2);
  for (const double step_s : {0.001, 0.0005}) {
    WorldSpec world_spec = testing::single_robot_world(model, 0.7);
    world_spec.step_s = step_s;
    World world(world_spec);
    const Controller roll = testing::flop_roller(table, model.motor.min_rest_length_m);
    std::set<int>& seen = faces[results.size()];
    results.push_back(run_episode(
        world,
        [&](const RobotReading& now, std::vector<double>& targets, std::uint32_t& mask) {
          if (now.base_face >= 0) seen.insert(now.base_face);
          roll(now, targets, mask);
        },
        spec));
  }
  ASSERT_FALSE(results[0].infeasible || results[1].infeasible);
  EXPECT_GT(results[0].final_reading.centre_of_mass_m.x, 5.0) << "it rolled toward +x";
  EXPECT_GE(faces[0].size(), 6u) << "over many faces: a roll, not a slide";
  EXPECT_NEAR(results[1].distance_m, results[0].distance_m, 0.05 * results[0].distance_m);
}

TEST(Episode, AnInfeasibleEpisodeScoresZeroAndKeepsItsDistance) {
  TensegrityModel model = testing::superball_preset();
  model.motor.tension_limit_n = 60.0;  // barely above the 56 N prestress
  WorldSpec world_spec = testing::single_robot_world(model, 0.7);
  World world(world_spec);
  EpisodeSpec spec;
  spec.duration_s = 10.0;
  spec.goal_m = Vec3{5.0, 0.0, 0.0};
  // Every muscle hauled in: tensions pass the limit and the motors pay out
  // until one is fully let out and still over it.
  const EpisodeResult result = run_episode(
      world,
      [&](const RobotReading&, std::vector<double>& targets, std::uint32_t& mask) {
        std::fill(targets.begin(), targets.end(), model.motor.min_rest_length_m);
        mask = 0xFFFFFFu;
      },
      spec);
  ASSERT_TRUE(result.infeasible);
  EXPECT_LT(result.end_time_s, spec.duration_s);
  EXPECT_EQ(result.score_m, 0.0);
  EXPECT_GT(result.distance_m, 0.0) << "the distance before the failure is still reported";
}

TEST(Episode, AFeasibleEpisodeScoresItsDistanceTowardTheGoal) {
  World world(testing::single_robot_world(testing::superball(20.0), 0.7));
  const EpisodeResult result = run_episode(world, square_wave(1.0), short_episode());
  ASSERT_FALSE(result.infeasible);
  EXPECT_EQ(result.score_m, result.distance_toward_goal_m);
}

TEST(WorldFile, ReadsRobotsTerrainAndOverrides) {
  const WorldSpec spec = parse_world(config::YamlField::load_string(R"(
step_s: 0.002
gravity: false
terrain: {type: incline, angle_deg: 5}
robots:
  - model: superball
    position_m: [1, 2, 0.8]
    yaw_deg: 90
    model_overrides: {motor: {speed_m_s: 0.1}}
  - model: superball-openloop
)",
                                                                    "world.yaml"));
  EXPECT_DOUBLE_EQ(spec.step_s, 0.002);
  EXPECT_FALSE(spec.gravity);
  EXPECT_NEAR(spec.terrain->height(1.0, 0.0), std::tan(5.0 * M_PI / 180.0), 1e-12);
  ASSERT_EQ(spec.robots.size(), 2u);
  EXPECT_DOUBLE_EQ(spec.robots[0].model.motor.speed_m_s, 0.1);
  EXPECT_DOUBLE_EQ(spec.robots[0].position_m.y, 2.0);
  EXPECT_NEAR(spec.robots[0].orientation[3], std::sin(M_PI / 4), 1e-12);
  EXPECT_DOUBLE_EQ(spec.robots[1].model.rods[0].mass_kg, 2.0);
}

TEST(WorldFile, BadEntriesNameTheirField) {
  try {
    parse_world(config::YamlField::load_string("robots:\n  - model: superbal\n", "w.yaml"));
    FAIL() << "an unknown model was accepted";
  } catch (const config::ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find("w.yaml:2:"), std::string::npos) << error.what();
  }
  EXPECT_THROW(
      parse_world(config::YamlField::load_string("robots: []\nterrain: {type: moon}\n", "w.yaml")),
      config::ConfigError);
}

}  // namespace
}  // namespace icosa::sim
