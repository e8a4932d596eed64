// Bar rewards G, L, D by hand; the reduced D equals the definition; partial D.
#include "coordination/rewards/bar_rewards.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace icosa::coordination::rewards {
namespace {

double f(double x, double c) { return x * std::exp(-x / c); }

TEST(BarRewards, ByHand) {
  const domains::BarProblem bar(4.0);
  const std::vector<int> choices{1, 1, 1, 3};
  const auto counts = bar.attendance(choices);
  EXPECT_NEAR(bar_local_reward(bar, counts, 1), f(3, 4), 1e-12);
  EXPECT_NEAR(bar_difference_reward(bar, counts, 1), f(3, 4) - f(2, 4), 1e-12);
  EXPECT_NEAR(bar_difference_reward(bar, counts, 3), f(1, 4), 1e-12);
  EXPECT_NEAR(bar_reward(bar, RewardKind::global, choices, 0), f(3, 4) + f(1, 4), 1e-12);
  EXPECT_NEAR(bar_reward(bar, RewardKind::local, choices, 3), f(1, 4), 1e-12);
  EXPECT_NEAR(bar_difference_by_definition(bar, choices, 0), f(3, 4) - f(2, 4), 1e-12);
}

TEST(BarRewards, ReducedDifferenceEqualsDefinitionOnRandomWeeks) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const domains::BarProblem bar(1.0 + trial % 9);
    std::uniform_int_distribution<int> day(0, 6);
    std::vector<int> choices(1 + trial % 40);
    for (int& c : choices) c = day(rng);
    const auto counts = bar.attendance(choices);
    for (std::size_t i = 0; i < choices.size(); ++i) {
      EXPECT_NEAR(bar_difference_reward(bar, counts, choices[i]),
                  bar_difference_by_definition(bar, choices, i), 1e-9);
    }
  }
}

TEST(BarRewards, PartialDifferenceSeesOnlyVisibleDays) {
  const domains::BarProblem bar(4.0);
  const std::vector<int> choices{2, 2, 2, 5};
  InformationMask only_tuesday(7);
  only_tuesday.set(2);
  // Day 2 visible: the full D. Day 5 hidden but it is alone there anyway.
  EXPECT_NEAR(bar_difference_partial(bar, choices, 0, only_tuesday), f(3, 4) - f(2, 4), 1e-12);
  EXPECT_NEAR(bar_difference_partial(bar, choices, 3, only_tuesday), f(1, 4), 1e-12);
  // Hiding day 2: the agent believes it is alone.
  const InformationMask nothing(7);
  EXPECT_NEAR(bar_difference_partial(bar, choices, 0, nothing), f(1, 4), 1e-12);
  // Full information is the full D.
  const InformationMask all(7, true);
  EXPECT_NEAR(bar_difference_partial(bar, choices, 1, all), f(3, 4) - f(2, 4), 1e-12);
}

}  // namespace
}  // namespace icosa::coordination::rewards
