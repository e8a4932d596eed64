// The chapter 5 trial sets and their runner: what each set varies, and that a trial's world
// really is changed (a push moves the robot sideways; stopped motors stay stopped).
#include "coordination/locomotion/flop_roll/flop_roll_trials.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <map>
#include <set>

#include "coordination/locomotion/learning_run.hpp"
#include "sim/world/world_file.hpp"

namespace icosa::coordination::locomotion::flop_roll {
namespace {

const std::string kPolicy = std::string(ICOSA_SOURCE_DIR) + "/config/policies/flop_roll.yaml";

sim::world::WorldSpec base_world(const FlopRollPolicy& policy) {
  sim::world::WorldSpec base;
  base.robots.push_back(learning_placement(sim::world::load_model_by_name(policy.model)));
  return base;
}

TEST(FlopRollTrials, EachSetVariesWhatItsFigureVaries) {
  FlopRollPolicy policy = load_flop_roll_policy(kPolicy);
  const auto trials = chapter5_trials(base_world(policy), policy, 2, 0.5);
  std::map<std::string, std::vector<const FlopRollTrial*>> groups;
  for (const auto& t : trials) groups[t.group].push_back(&t);
  ASSERT_EQ(groups["directions"].size(), 12u);
  std::set<int> angles;
  for (const auto* t : groups["directions"]) {
    const sim::geometry::Vec3& g = t->route.waypoints.back().goal_m;
    EXPECT_NEAR(std::hypot(g.x, g.y), 20.0, 1e-9);
    EXPECT_EQ(t->route.tolerance_m, 0.5);
    angles.insert(static_cast<int>(std::lround(std::atan2(g.y, g.x) * 180.0 / M_PI + 360)) % 360);
  }
  EXPECT_EQ(angles.size(), 12u) << "12 different directions";
  ASSERT_EQ(groups["targets"].size(), 1u);
  EXPECT_EQ(groups["targets"][0]->route.waypoints.size(), 3u);
  EXPECT_EQ(*groups["targets"][0]->route.waypoints[0].until_s, 20.0);
  ASSERT_EQ(groups["disabled"].size(), 24u);
  for (std::size_t m = 0; m < 24; ++m) {
    EXPECT_EQ(groups["disabled"][m]->actuated, 0xFFFFFFu & ~(1u << m)) << "only muscle " << m;
  }
  ASSERT_EQ(groups["noise"].size(), 10u) << "5 levels x 2 runs";
  EXPECT_EQ(groups["noise"].back()->world.actuation_noise_percent, 200.0);
  ASSERT_EQ(groups["motor_speed"].size(), 4u);
  EXPECT_EQ(groups["motor_speed"].back()->world.robots[0].model.motor.speed_m_s, 0.02);

  policy.actuated_muscles = {0, 3, 5, 6, 9, 10, 12, 15, 16, 19, 21, 22};
  std::size_t disabled = 0;
  for (const auto& t : chapter5_trials(base_world(policy), policy, 1, 0.5)) {
    if (t.group == "disabled") ++disabled;
    if (t.group == "noise") {
      EXPECT_EQ(std::popcount(t.actuated), 12);
    }
  }
  EXPECT_EQ(disabled, 12u) << "only actuated muscles can be disabled";
}

TEST(FlopRollTrials, APushMovesTheRobotSidewaysAndStoppedMotorsStop) {
  const FlopRollPolicy policy = load_flop_roll_policy(kPolicy);
  std::vector<FlopRollTrial> trials;  // pushed, unpushed, and one to stop every motor of
  for (const auto& t : chapter5_trials(base_world(policy), policy, 1, 0.5)) {
    if (t.group == "impulses") trials.push_back(t);
  }
  ASSERT_EQ(trials.size(), 2u);
  ASSERT_FALSE(trials[0].impulses.empty());
  trials.push_back(trials[1]);
  for (auto& t : trials) {
    t.time_s = 4.0;
    for (auto& impulse : t.impulses) impulse.time_s = impulse.time_s == 20.0 ? 1.0 : 100.0;
  }
  trials[2].actuated = 0;  // every motor stopped: it cannot flop
  const auto results = run_trials(policy, trials, 2, 0.25);
  ASSERT_EQ(results[0].path.size(), 17u) << "every 0.25 s from 0 to 4 s";
  // A quarter second after the push at 1 s (the closed loop then reacts as it will).
  const double pushed = results[0].path[5].y, unpushed = results[1].path[5].y;
  EXPECT_GT(pushed - unpushed, 0.2) << "30 N s sideways on a 12 kg robot";
  EXPECT_EQ(results[0].path[4].y, results[1].path[4].y) << "the same until the push";
  EXPECT_LT(results[2].result.outcome.distance_m, 0.1) << "no motor, no rolling";
  EXPECT_GT(results[1].result.outcome.distance_m, 0.3);
}

}  // namespace
}  // namespace icosa::coordination::locomotion::flop_roll
