// The episode loop: deterministic, controllers at their instants, one rule for infeasibility.
#include "sim/world/episode.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "sim/world/world_file.hpp"
#include "tests/sim/world/flop_roller.hpp"
#include "tests/sim/world/world_fixtures.hpp"

namespace icosa::sim::world {
namespace {

// Muscle i follows a square wave of period `period_s`, phase-shifted by i.
ControlFunction square_wave(double period_s) {
  return [period_s](const RobotReading& now, std::vector<double>& targets, std::uint32_t& mask) {
    for (std::size_t i = 0; i < targets.size(); ++i) {
      const double phase = std::fmod(now.time_s / period_s + i / 24.0, 1.0);
      targets[i] = phase < 0.5 ? 0.75 : 0.95;
    }
    mask = 0xFFFFFFu;
  };
}

const geometry::Vec3 kGoal{5.0, 0.0, 0.0};

// 1.5 s with a controller every 50 ms.
EpisodeSpec short_episode(const World& world) { return episode_of(world, 1.5, 0.05); }

// One robot's episode from the world's initial state.
EpisodeOutcome run_alone(World& world, Controller& controller, const EpisodeSpec& spec,
                         const EpisodeHook& hook = {}) {
  world.reset();
  Controller* const controllers[] = {&controller};
  return run_episode(world, controllers, spec, hook).at(0);
}

TEST(Episode, SameControllerSameResult) {
  World world(testing::single_robot_world(testing::superball(20.0), 0.7));
  std::vector<double> sampled_s;
  const EpisodeHook every_50_ms = [&](long steps) {
    if (steps % 50 == 0) sampled_s.push_back(world.time_s());
  };
  FunctionController first(square_wave(1.0), 24, kGoal), second(square_wave(1.0), 24, kGoal);
  const EpisodeOutcome a = run_alone(world, first, short_episode(world), every_50_ms);
  const EpisodeOutcome b = run_alone(world, second, short_episode(world));
  EXPECT_EQ(a.distance_m, b.distance_m);
  EXPECT_EQ(a.distance_toward_goal_m, b.distance_toward_goal_m);
  EXPECT_GT(a.distance_m, 0.0) << "the robot moved";
  EXPECT_NEAR(a.end_time_s, 1.5, 1e-9);
  ASSERT_EQ(sampled_s.size(), 31u) << "the hook sees step 0 and every step after";
  EXPECT_NEAR(sampled_s.back(), 1.5, 1e-9);
}

// Counts its control instants and commands nothing.
class CountingController : public Controller {
 public:
  std::optional<MotorCommand> control(const ControlInstant& now) override {
    instants.push_back(now.index());
    return std::nullopt;
  }
  std::vector<long> instants;
};

TEST(Episode, ControllersRunAtEveryControlInstantBeforeItsStep) {
  World world(testing::single_robot_world(testing::superball(20.0), 0.7));
  CountingController counting;
  Controller* const controllers[] = {&counting};
  EpisodeSpec spec{1000, 100};
  run_episode(world, controllers, spec);
  EXPECT_EQ(counting.instants, (std::vector<long>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
  counting.instants.clear();
  spec.control_at_end = true;
  run_episode(world, controllers, spec);
  EXPECT_EQ(counting.instants.size(), 11u) << "and at the end, when asked";
  EXPECT_NEAR(world.time_s(), 2.0, 1e-9) << "each episode goes on from the world's state";
}

// The step size is a numerical choice, not physics: a rolling episode (30 s of
// flop and roll toward +x, tests/sim/world/flop_roller.hpp) ends within 5 % of the
// same distance at 1 ms and at 0.5 ms (measured: 7.26 and 7.48 m; 7.35 at 0.25 ms).
TEST(Episode, AnAbstractEpisodeEndsAtTheSameDistanceAtHalfTheStep) {
  const model::TensegrityModel model = testing::superball_preset();
  const auto table = testing::load_flop_table(std::string(ICOSA_SOURCE_DIR) +
                                              "/tests/sim/world/fixtures/flops_superball.txt");
  std::vector<EpisodeOutcome> results;
  std::vector<double> end_x;
  std::vector<std::set<int>> faces(2);
  for (const double step_s : {0.001, 0.0005}) {
    WorldSpec world_spec = testing::single_robot_world(model, 0.7);
    world_spec.step_s = step_s;
    World world(world_spec);
    const ControlFunction roll = testing::flop_roller(table, model.motor.min_rest_length_m);
    std::set<int>& seen = faces[results.size()];
    FunctionController roller(
        [&](const RobotReading& now, std::vector<double>& targets, std::uint32_t& mask) {
          if (now.base_face >= 0) seen.insert(now.base_face);
          roll(now, targets, mask);
        },
        model.muscles.size());
    results.push_back(run_alone(world, roller, episode_of(world, 30.0, 0.1)));
    end_x.push_back(world.read(0).centre_of_mass_m.x);
  }
  ASSERT_FALSE(results[0].infeasible || results[1].infeasible);
  EXPECT_GT(end_x[0], 5.0) << "it rolled toward +x";
  EXPECT_GE(faces[0].size(), 6u) << "over many faces: a roll, not a slide";
  EXPECT_NEAR(results[1].distance_m, results[0].distance_m, 0.05 * results[0].distance_m);
}

// Every muscle hauled in: with a tension limit barely above the 56 N prestress the
// tensions pass the limit and the motors pay out until one is fully let out and still
// over it.
ControlFunction haul_in(const model::MotorSpec& motor) {
  return [&motor](const RobotReading&, std::vector<double>& targets, std::uint32_t& mask) {
    std::fill(targets.begin(), targets.end(), motor.min_rest_length_m);
    mask = 0xFFFFFFu;
  };
}

TEST(Episode, AnInfeasibleRobotScoresZeroAndTheEpisodeGoesOnToItsEnd) {
  model::TensegrityModel weak = testing::superball_preset();
  weak.motor.tension_limit_n = 60.0;
  WorldSpec world_spec = testing::single_robot_world(weak, 0.7);
  world_spec.robots.push_back(world_spec.robots[0]);
  world_spec.robots[1].model = testing::superball(20.0);
  world_spec.robots[1].position_m.y = 5.0;
  World world(world_spec);
  FunctionController hauling(haul_in(weak.motor), 24, kGoal);
  FunctionController waving(square_wave(1.0), 24);
  Controller* const controllers[] = {&hauling, &waving};
  const auto outcomes = run_episode(world, controllers, episode_of(world, 10.0, 0.1));
  const EpisodeOutcome& failed = outcomes[0];
  ASSERT_TRUE(failed.infeasible);
  EXPECT_GT(failed.infeasible_time_s, 0.0);
  EXPECT_LT(failed.infeasible_time_s, 10.0);
  EXPECT_NEAR(failed.end_time_s, 10.0, 1e-9) << "the episode went on to its end";
  EXPECT_EQ(failed.score_m, 0.0);
  EXPECT_GT(failed.distance_m, 0.0) << "its distances are still reported";
  EXPECT_NE(failed.distance_toward_goal_m, 0.0);
  EXPECT_FALSE(outcomes[1].infeasible) << "the other robot is not cut short";
  EXPECT_EQ(outcomes[1].infeasible_time_s, -1.0);
  EXPECT_EQ(outcomes[1].score_m, outcomes[1].distance_m) << "no goal: its distance";
}

TEST(Episode, AFeasibleEpisodeScoresItsDistanceTowardTheGoal) {
  World world(testing::single_robot_world(testing::superball(20.0), 0.7));
  FunctionController waving(square_wave(1.0), 24, kGoal);
  const EpisodeOutcome result = run_alone(world, waving, short_episode(world));
  ASSERT_FALSE(result.infeasible);
  EXPECT_EQ(result.score_m, result.distance_toward_goal_m);
  EXPECT_EQ(result.distance_toward_goal_m,
            result.start_distance_to_goal_m - result.end_distance_to_goal_m);
}

TEST(Episode, NeedsOneControllerSlotPerRobot) {
  World world(testing::single_robot_world(testing::superball(20.0), 0.7));
  EXPECT_THROW(run_episode(world, {}, EpisodeSpec{10, 1}), std::invalid_argument);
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
}  // namespace icosa::sim::world
