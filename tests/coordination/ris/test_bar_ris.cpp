// Table 6.1: the RIS of the bar problem is the diagonal for D and L, everything for G;
// D from the RIS alone equals full-information D.
#include "coordination/ris/bar_ris.hpp"

#include <gtest/gtest.h>

#include <random>

#include "coordination/rewards/bar_rewards.hpp"

namespace icosa::coordination::ris {
namespace {

TEST(BarRis, DiagonalForDAndLEverythingForG) {
  for (const double capacity : {2.0, 4.0, 6.0}) {
    const domains::BarProblem bar(capacity);
    for (const rewards::RewardKind kind :
         {rewards::RewardKind::difference, rewards::RewardKind::local}) {
      const RisTable table = make_bar_ris(bar, kind);
      for (std::size_t a = 0; a < 7; ++a) {
        for (std::size_t b = 0; b < 7; ++b) EXPECT_EQ(table.contains(a, b), a == b);
      }
    }
    const RisTable global = make_bar_ris(bar, rewards::RewardKind::global);
    for (std::size_t a = 0; a < 7; ++a) EXPECT_EQ(global.of(a).visible_count(), 7u);
  }
}

TEST(BarRis, DifferenceOnTheRisEqualsFullDifference) {
  const domains::BarProblem bar(6.0);
  const RisTable table = make_bar_ris(bar, rewards::RewardKind::difference);
  std::mt19937_64 rng(2);
  std::uniform_int_distribution<int> day(0, 6);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<int> choices(60);
    for (int& c : choices) c = day(rng);
    const auto counts = bar.attendance(choices);
    for (std::size_t i = 0; i < choices.size(); ++i) {
      const auto& ris = table.of(static_cast<std::size_t>(choices[i]));
      EXPECT_NEAR(bar_difference_partial(bar, choices, i, ris),
                  rewards::bar_difference_reward(bar, counts, choices[i]), 1e-12);
      EXPECT_DOUBLE_EQ(ris.fraction(), 1.0 / 7.0);
    }
  }
}

}  // namespace
}  // namespace icosa::coordination::ris
