// The flop-and-roll evaluator's energy-aware score: over its budget, the gain times budget /
// motor work, the work its player metered, which is the work the trials' energy meter
// measures.
#include "coordination/locomotion/flop_roll/flop_roll_evaluator.hpp"

#include <gtest/gtest.h>

#include <random>

#include "coordination/locomotion/flop_roll/flop_roll_playback.hpp"
#include "sim/model/tensegrity_model.hpp"
#include "sim/sensors/energy_meter.hpp"

namespace icosa::coordination::locomotion::flop_roll {
namespace {

FlopRollSetup setup_with(double budget_kj) {
  FlopRollSetup setup;
  setup.robot = learning_placement(sim::model::load_model_preset("superball"));
  setup.episode_s = 4.0;
  setup.control_period_s = 0.01;
  setup.batch = 2;
  setup.threads = 1;
  setup.energy_budget_kj = budget_kj;
  return setup;
}

// A random team of 24 roles, two lengths each in 0.75-1.05 m.
std::vector<coevolution::Genome> random_roles(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<coevolution::Genome> genomes(24, coevolution::Genome(2));
  for (auto& g : genomes) {
    for (double& x : g) x = 0.75 + 0.3 * static_cast<double>(rng() >> 11) * 0x1.0p-53;
  }
  return genomes;
}

std::vector<const coevolution::Genome*> pointers_to(const std::vector<coevolution::Genome>& g) {
  std::vector<const coevolution::Genome*> team;
  for (const auto& genome : g) team.push_back(&genome);
  return team;
}

TEST(FlopRollEvaluator, OverItsEnergyBudgetALossStaysALoss) {
  const auto genomes = random_roles(4);  // this team loses ground in its 4 s
  FlopRollEvaluator plain(setup_with(0.0)), thrifty(setup_with(0.01));
  const TeamOutcome a = plain.run({pointers_to(genomes)}).front();
  ASSERT_LT(a.score_m, 0.0);
  EXPECT_EQ(thrifty.run({pointers_to(genomes)}).front().score_m, a.score_m);
}

TEST(FlopRollEvaluator, OverItsEnergyBudgetAGainIsScaledByBudgetOverWork) {
  FlopRollEvaluator plain(setup_with(0.0)), thrifty(setup_with(0.01)), lavish(setup_with(1e3));
  // The first of these random teams that gains toward its goal.
  std::vector<coevolution::Genome> genomes;
  TeamOutcome a;
  for (std::uint64_t seed = 5; seed < 25 && !(a.score_m > 0.0); ++seed) {
    genomes = random_roles(seed);
    a = plain.run({pointers_to(genomes)}).front();
  }
  ASSERT_GT(a.score_m, 0.0) << "no team of 20 gained";
  const auto team = pointers_to(genomes);
  const TeamOutcome b = thrifty.run({team}).front();
  EXPECT_EQ(lavish.run({team}).front().score_m, a.score_m) << "within the budget: the gain";
  ASSERT_FALSE(a.infeasible);
  EXPECT_EQ(a.distance_toward_goal_m, b.distance_toward_goal_m) << "the same episode";
  EXPECT_EQ(a.score_m, a.distance_toward_goal_m);

  // The same episode played here, its motor work metered by the player and by the trials'
  // energy meter every 10 ms.
  const FlopRollSetup setup = setup_with(0.0);
  sim::world::WorldSpec spec;
  spec.robots.push_back(setup.robot);
  spec.robots_collide = false;
  sim::world::World world(spec);
  world.reset();
  const double angle = goal_angle_of(team, setup.seed);
  FlopRollRobot robot{
      std::make_shared<PooledFlopPolicy>(setup.robot.model, pooled_lengths_of(team)),
      {{{{100 * std::cos(angle), 100 * std::sin(angle), 0}, std::nullopt}}, 0.0},
      0xFFFFFFu,
      nullptr};
  sim::sensors::EnergyMeter meter(setup.robot.model, sim::sensors::BatterySpec{});
  const auto result = play_flop_roll(world, {robot}, 4000, 0.01, [&](long steps) {
    if (steps % 10 == 0) meter.observe(world.read(0));
  })[0];
  EXPECT_EQ(result.outcome.distance_toward_goal_m, a.distance_toward_goal_m);
  EXPECT_GT(result.motor_work_j, 10.0) << "rolling costs work";
  EXPECT_NEAR(result.motor_work_j, meter.motor_work_j(), 0.02 * meter.motor_work_j());
  EXPECT_NEAR(b.score_m, a.score_m * 0.01 / (result.motor_work_j / 1000.0), 1e-12);
}

}  // namespace
}  // namespace icosa::coordination::locomotion::flop_roll
