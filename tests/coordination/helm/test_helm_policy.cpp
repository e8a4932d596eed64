#include "coordination/helm/helm_policy.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <vector>

#include "coordination/helm/abstract_poi_domain.hpp"
#include "coordination/helm/flat_policy.hpp"
#include "sim/config/config_error.hpp"

namespace icosa::coordination::helm {
namespace {

using sim::abstract::AbstractRobot;

const TaskStateSpec kSpec{70.7, 10.0, 4.0};

std::vector<AbstractRobot> random_robots(std::mt19937_64& rng, std::size_t n) {
  std::uniform_real_distribution<double> x(0.0, 50.0), h(-3.1, 3.1);
  std::vector<AbstractRobot> robots(n);
  for (auto& r : robots) r = {x(rng), x(rng), h(rng)};
  return robots;
}

std::vector<domains::Poi> random_pois(std::mt19937_64& rng, std::size_t n) {
  std::uniform_real_distribution<double> x(0.0, 50.0);
  std::vector<domains::Poi> pois(n);
  for (auto& p : pois) p = {{x(rng), x(rng)}, 1.0};
  return pois;
}

// Adds `value` to Q(s_p, action) of robot `agent` for the state of task `poi`.
void raise_task(HelmPolicy& policy, std::span<const AbstractRobot> robots,
                std::span<const domains::Poi> pois, std::size_t agent, std::size_t poi, int action,
                double value) {
  std::vector<std::uint32_t> f;
  policy.coder().active_features(task_state(kSpec, robots, pois, agent, poi), f);
  auto w = policy.learner(agent).weights();
  for (auto feature : f)
    w[feature * kAbstractActions + static_cast<std::size_t>(action)] += value / 4;
}

void randomise(HelmPolicy& policy, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  for (std::size_t i = 0; i < policy.agent_count(); ++i) {
    for (double& w : policy.learner(i).weights()) w = g(rng);
  }
}

TEST(HelmPolicy, PicksTheTaskWithTheHighestQ) {
  // Three POIs in different directions and distances, so their task states differ.
  const std::vector<AbstractRobot> robots{{25.0, 25.0, 0.0}, {40.0, 40.0, 1.0}};
  const std::vector<domains::Poi> pois{
      {{45.0, 25.0}, 1.0}, {{25.0, 5.0}, 1.0}, {{10.0, 40.0}, 1.0}};
  HelmPolicy policy(kSpec, 2, learners::SarsaParams{});
  raise_task(policy, robots, pois, 0, 2, kStraight, 5.0);
  EXPECT_EQ(policy.choose_task(robots, pois, 0), 2u);
  EXPECT_NEAR(policy.task_value(robots, pois, 0, 2), 5.0, 1e-12);
  EXPECT_EQ(policy.choose_action(robots, pois, 0), kStraight);
  raise_task(policy, robots, pois, 0, 1, kTurnRight, 7.0);
  EXPECT_EQ(policy.choose_task(robots, pois, 0), 1u);
  EXPECT_EQ(policy.choose_action(robots, pois, 0), kTurnRight);
  // Robot 1 has its own learner: untouched, all ties, the first POI.
  EXPECT_EQ(policy.choose_task(robots, pois, 1), 0u);
  // max_a Q counts, whichever action holds the value.
  raise_task(policy, robots, pois, 1, 2, kTurnLeft, 1.0);
  EXPECT_EQ(policy.choose_task(robots, pois, 1), 2u);
  EXPECT_THROW(policy.choose_task(robots, {}, 0), std::invalid_argument);
}

TEST(HelmPolicy, FastInnerLoopAgreesWithChooseTask) {
  std::mt19937_64 rng(21);
  HelmPolicy policy(kSpec, 6, learners::SarsaParams{});
  randomise(policy, rng);
  for (int scene = 0; scene < 50; ++scene) {
    const auto robots = random_robots(rng, 6);
    const auto pois = random_pois(rng, 9);
    std::vector<int> near(pois.size());
    count_robots_near(pois, robots, kSpec.density_radius, near);
    for (std::size_t i = 0; i < robots.size(); ++i) {
      std::vector<std::uint32_t> best(4), keep(4), expected;
      const auto pick = policy.best_task(robots[i], i, pois, near, best, 3, keep);
      ASSERT_EQ(pick.poi, policy.choose_task(robots, pois, i));
      ASSERT_DOUBLE_EQ(pick.value, policy.task_value(robots, pois, i, pick.poi));
      policy.coder().active_features(task_state(kSpec, robots, pois, i, 3), expected);
      ASSERT_EQ(keep, expected);
    }
  }
}

TEST(HelmPolicy, SaveLoadGivesTheSameChoices) {
  std::mt19937_64 rng(4);
  HelmPolicy policy(kSpec, 4, learners::SarsaParams{0.2, 0.9, 0.05, 0.0});
  randomise(policy, rng);
  const auto file = std::filesystem::temp_directory_path() /
                    ("icosa_helm_policy_" + std::to_string(::getpid()) + ".json");
  policy.save(file);
  const HelmPolicy back = HelmPolicy::load(file);
  EXPECT_EQ(back.agent_count(), 4u);
  EXPECT_DOUBLE_EQ(back.state_spec().distance_max, kSpec.distance_max);
  for (int scene = 0; scene < 100; ++scene) {
    const auto robots = random_robots(rng, 5);  // a team larger than the learners: wraps
    const auto pois = random_pois(rng, 7);
    for (std::size_t i = 0; i < robots.size(); ++i) {
      ASSERT_EQ(back.choose_task(robots, pois, i), policy.choose_task(robots, pois, i));
      ASSERT_EQ(back.choose_action(robots, pois, i), policy.choose_action(robots, pois, i));
      ASSERT_EQ(back.task_value(robots, pois, i, 2), policy.task_value(robots, pois, i, 2));
    }
  }
  // Bad files are ConfigErrors naming the file.
  { std::ofstream(file) << "{not json"; }
  EXPECT_THROW(HelmPolicy::load(file), sim::config::ConfigError);
  { std::ofstream(file) << R"({"kind": "flat_policy"})"; }
  EXPECT_THROW(HelmPolicy::load(file), sim::config::ConfigError);
  std::filesystem::remove(file);
  EXPECT_THROW(HelmPolicy::load(file), sim::config::ConfigError);
}

TEST(FlatPolicy, SaveLoadGivesTheSameChoices) {
  std::mt19937_64 rng(8);
  FlatPolicy policy(QuadrantStateSpec{}, 3, learners::SarsaParams{});
  std::normal_distribution<double> g(0.0, 1.0);
  for (std::size_t i = 0; i < 3; ++i) {
    for (double& w : policy.learner(i).weights()) w = g(rng);
  }
  const auto file = std::filesystem::temp_directory_path() /
                    ("icosa_flat_policy_" + std::to_string(::getpid()) + ".json");
  policy.save(file);
  const FlatPolicy back = FlatPolicy::load(file);
  std::filesystem::remove(file);
  int differing_actions = 0;
  for (int scene = 0; scene < 100; ++scene) {
    const auto robots = random_robots(rng, 3);
    const auto pois = random_pois(rng, 4);
    for (std::size_t i = 0; i < robots.size(); ++i) {
      ASSERT_EQ(back.choose_action(robots, pois, i), policy.choose_action(robots, pois, i));
      differing_actions += policy.choose_action(robots, pois, i) != kTurnLeft ? 1 : 0;
    }
  }
  EXPECT_GT(differing_actions, 0);  // the scenes do exercise different choices
  EXPECT_THROW(FlatPolicy::from_json(nlohmann::json{{"kind", "helm_policy"}}),
               std::invalid_argument);
}

}  // namespace
}  // namespace icosa::coordination::helm
