// The stateless action-value learner: the update rule, epsilon-greedy, learning a bandit.
#include "coordination/stateless/action_value_learner.hpp"

#include <gtest/gtest.h>

namespace icosa::coordination::stateless {
namespace {

TEST(ActionValueLearner, UpdateMovesQTowardTheReward) {
  ActionValueLearner learner(3, {0.5, 0.0, 1.0});
  learner.update(1, 3.0);  // 1 + 0.5 (3 - 1) = 2
  EXPECT_DOUBLE_EQ(learner.q(1), 2.0);
  learner.update(1, 0.0);  // 2 + 0.5 (0 - 2) = 1
  EXPECT_DOUBLE_EQ(learner.q(1), 1.0);
  EXPECT_DOUBLE_EQ(learner.q(0), 1.0);
  EXPECT_THROW(ActionValueLearner(0, {}), std::invalid_argument);
  EXPECT_THROW(ActionValueLearner(2, {1.5, 0.1, 0.0}), std::invalid_argument);
}

TEST(ActionValueLearner, GreedyBreaksTiesAtRandomAndEpsilonExplores) {
  ActionValueLearner learner(4, {0.1, 0.0, 0.0});
  learner.update(3, -1.0);
  std::mt19937_64 rng(1);
  std::vector<int> picks(4, 0);
  for (int k = 0; k < 3000; ++k) ++picks[learner.choose(rng)];
  EXPECT_EQ(picks[3], 0) << "epsilon 0 never picks the worse action";
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(picks[a] / 3000.0, 1.0 / 3.0, 0.05);
  learner.set_epsilon(1.0);
  std::fill(picks.begin(), picks.end(), 0);
  for (int k = 0; k < 4000; ++k) ++picks[learner.choose(rng)];
  EXPECT_NEAR(picks[3] / 4000.0, 0.25, 0.04);
}

TEST(ActionValueLearner, LearnsTheBestArmOfANoisyBandit) {
  const double means[] = {0.2, 0.5, 0.9, 0.4};
  std::mt19937_64 rng(9);
  std::normal_distribution<double> noise(0.0, 0.3);
  ActionValueLearner learner(4, {0.1, 0.1, 0.0});
  double early = 0.0, late = 0.0;
  for (int t = 0; t < 2000; ++t) {
    const std::size_t a = learner.choose(rng);
    const double r = means[a] + noise(rng);
    if (t < 100) early += means[a] / 100.0;
    if (t >= 1900) late += means[a] / 100.0;
    learner.update(a, r);
  }
  EXPECT_EQ(learner.greedy(rng), 2u);
  EXPECT_NEAR(learner.q(2), 0.9, 0.15);
  EXPECT_GT(late, early + 0.15) << "the chosen arms got better";
}

}  // namespace
}  // namespace icosa::coordination::stateless
