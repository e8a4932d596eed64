// The headless episode API: deterministic, and parallel runs equal serial ones.
#include "sim/world/episode.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/world/world_file.hpp"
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
