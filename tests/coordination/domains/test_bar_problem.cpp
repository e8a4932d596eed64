// The bar problem's G = sum_d x_d e^(-x_d/c), by hand.
#include "coordination/domains/bar_problem.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace icosa::coordination::domains {
namespace {

TEST(BarProblem, GlobalRewardByHand) {
  const BarProblem bar(3.0);
  EXPECT_EQ(bar.days(), 7u);
  const std::vector<int> choices{0, 0, 2, 6, 6, 6};
  const auto counts = bar.attendance(choices);
  EXPECT_EQ(counts, (std::vector<int>{2, 0, 1, 0, 0, 0, 3}));
  const double expected = 2 * std::exp(-2.0 / 3) + 1 * std::exp(-1.0 / 3) + 3 * std::exp(-1.0);
  EXPECT_NEAR(bar.global_reward(counts), expected, 1e-12);
  EXPECT_NEAR(bar.global_reward_of_choices(choices), expected, 1e-12);
  EXPECT_THROW(bar.attendance(std::vector<int>{7}), std::out_of_range);
}

TEST(BarProblem, DayRewardPeaksAtCapacity) {
  const BarProblem bar(6.0);
  EXPECT_GT(bar.day_reward(6), bar.day_reward(5));
  EXPECT_GT(bar.day_reward(6), bar.day_reward(7));
  EXPECT_DOUBLE_EQ(bar.day_reward(0), 0.0);
}

}  // namespace
}  // namespace icosa::coordination::domains
