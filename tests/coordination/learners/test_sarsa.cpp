#include "coordination/learners/sarsa.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "coordination/learners/tile_coder.hpp"

namespace icosa::coordination::learners {
namespace {

// A deterministic chain 0 .. kGoal: action 1 moves one state toward the goal, action 0 one
// state back (0 stays at 0); reaching the goal ends the episode with reward 1, every other
// step gives 0. One feature per state (tabular), so Q(s, forward) of the greedy policy is
// gamma^(k - 1) from k steps away.
constexpr int kGoal = 8;

void run_chain_episode(LinearSarsa& sarsa, std::mt19937_64& rng) {
  int s = 0;
  std::array<std::uint32_t, 1> f{0};
  int a = sarsa.choose(f, rng);
  for (int step = 0; step < 1000; ++step) {
    const int next = a == 1 ? s + 1 : std::max(0, s - 1);
    if (next == kGoal) {
      sarsa.update_terminal(f, a, 1.0);
      return;
    }
    const std::array<std::uint32_t, 1> f_next{static_cast<std::uint32_t>(next)};
    const int a_next = sarsa.choose(f_next, rng);
    sarsa.update(f, a, 0.0, f_next, a_next);
    s = next;
    f = f_next;
    a = a_next;
  }
}

TEST(LinearSarsa, ChainConvergesToTheDiscountedValue) {
  const double gamma = 0.9;
  LinearSarsa sarsa(kGoal, 2, SarsaParams{0.5, gamma, 0.2, 0.0});
  std::mt19937_64 rng(11);
  for (int e = 0; e < 400; ++e) run_chain_episode(sarsa, rng);
  sarsa.set_epsilon(0.0);  // then on-policy values are those of the greedy policy
  for (int e = 0; e < 400; ++e) run_chain_episode(sarsa, rng);
  for (int s = 0; s < kGoal; ++s) {
    const std::array<std::uint32_t, 1> f{static_cast<std::uint32_t>(s)};
    const int k = kGoal - s;
    EXPECT_EQ(sarsa.greedy(f), 1) << "state " << s;
    EXPECT_NEAR(sarsa.q(f, 1), std::pow(gamma, k - 1), 1e-6) << "state " << s;
    EXPECT_NEAR(sarsa.max_q(f), std::pow(gamma, k - 1), 1e-6) << "state " << s;
  }
}

TEST(LinearSarsa, QIsInitialValuePlusTheSumOfActiveWeights) {
  LinearSarsa sarsa(10, 3, SarsaParams{0.4, 0.9, 0.0, 2.0});
  const std::array<std::uint32_t, 2> f{1, 7};
  EXPECT_DOUBLE_EQ(sarsa.q(f, 2), 2.0);
  // One terminal update moves Q(s, a) by alpha * (target - Q) and no other action.
  sarsa.update_terminal(f, 2, 7.0);
  EXPECT_DOUBLE_EQ(sarsa.q(f, 2), 2.0 + 0.4 * 5.0);
  EXPECT_DOUBLE_EQ(sarsa.q(f, 1), 2.0);
  EXPECT_DOUBLE_EQ(sarsa.weights()[1 * 3 + 2], 0.4 * 5.0 / 2.0);
  // SARSA target r + gamma Q(s', a').
  const std::array<std::uint32_t, 2> g{3, 4};
  sarsa.update(g, 0, 1.0, f, 2);
  EXPECT_DOUBLE_EQ(sarsa.q(g, 0), 2.0 + 0.4 * (1.0 + 0.9 * 4.0 - 2.0));
}

TEST(LinearSarsa, LearnsAContinuousTargetThroughTileCoding) {
  // Regression of a smooth function of one variable by terminal updates: generalisation over
  // overlapping tiles gives a small error between the training points.
  const TileCoder coder({{0.0, 1.0}}, 11, 4);
  LinearSarsa sarsa(coder.feature_count(), 1, SarsaParams{0.2, 0.0, 0.0, 0.0});
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::uint32_t> f;
  for (int i = 0; i < 20000; ++i) {
    const double x = u(rng);
    coder.active_features(std::array<double, 1>{x}, f);
    sarsa.update_terminal(f, 0, std::sin(3.0 * x));
  }
  for (double x = 0.05; x < 1.0; x += 0.1) {
    coder.active_features(std::array<double, 1>{x}, f);
    EXPECT_NEAR(sarsa.q(f, 0), std::sin(3.0 * x), 0.08) << x;
  }
}

TEST(LinearSarsa, EpsilonGreedyExploresAtTheStatedRate) {
  LinearSarsa sarsa(4, 3, SarsaParams{0.1, 0.9, 0.3, 0.0});
  const std::array<std::uint32_t, 1> f{2};
  sarsa.update_terminal(f, 1, 5.0);  // action 1 is greedy
  std::mt19937_64 rng(5);
  const int n = 200000;
  std::array<int, 3> counts{};
  for (int i = 0; i < n; ++i) ++counts[static_cast<std::size_t>(sarsa.choose(f, rng))];
  // Non-greedy with probability epsilon * (A - 1) / A = 0.2, each other action 0.1.
  EXPECT_NEAR(static_cast<double>(counts[0]) / n, 0.1, 0.005);
  EXPECT_NEAR(static_cast<double>(counts[2]) / n, 0.1, 0.005);
  EXPECT_NEAR(static_cast<double>(counts[1]) / n, 0.8, 0.005);

  sarsa.set_epsilon(0.0);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(sarsa.choose(f, rng), 1);
  // Ties are broken at random (greedy() takes the lowest index).
  const std::array<std::uint32_t, 1> fresh{0};
  counts = {};
  for (int i = 0; i < 30000; ++i) ++counts[static_cast<std::size_t>(sarsa.choose(fresh, rng))];
  for (int c : counts) EXPECT_NEAR(c / 30000.0, 1.0 / 3.0, 0.02);
  EXPECT_EQ(sarsa.greedy(fresh), 0);
}

TEST(LinearSarsa, JsonRoundTripGivesIdenticalQ) {
  const TileCoder coder({{0.0, 1.0}, {-1.0, 1.0}, {0.0, 4.0}});
  LinearSarsa sarsa(coder.feature_count(), 3, SarsaParams{0.13, 0.95, 0.07, 0.25});
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 4.0);
  std::vector<std::uint32_t> f, g;
  for (int i = 0; i < 2000; ++i) {
    coder.active_features(std::array<double, 3>{u(rng), u(rng), u(rng)}, f);
    coder.active_features(std::array<double, 3>{u(rng), u(rng), u(rng)}, g);
    sarsa.update(f, i % 3, u(rng), g, (i + 1) % 3);
  }
  const LinearSarsa back = LinearSarsa::from_json(nlohmann::json::parse(sarsa.to_json().dump()));
  EXPECT_EQ(back.actions(), 3);
  EXPECT_DOUBLE_EQ(back.params().gamma, 0.95);
  EXPECT_DOUBLE_EQ(back.params().epsilon, 0.07);
  ASSERT_EQ(back.weights().size(), sarsa.weights().size());
  for (std::size_t i = 0; i < back.weights().size(); ++i) {
    ASSERT_EQ(back.weights()[i], sarsa.weights()[i]) << i;  // bit for bit
  }
  for (int i = 0; i < 200; ++i) {
    coder.active_features(std::array<double, 3>{u(rng), u(rng), u(rng)}, f);
    for (int a = 0; a < 3; ++a) ASSERT_EQ(back.q(f, a), sarsa.q(f, a));
  }
  nlohmann::json bad = sarsa.to_json();
  bad["weights"].erase(0);
  EXPECT_THROW(LinearSarsa::from_json(bad), std::invalid_argument);
  EXPECT_THROW(LinearSarsa::from_json(nlohmann::json{{"kind", "other"}}), std::invalid_argument);
}

TEST(LinearSarsa, RejectsBadParameters) {
  EXPECT_THROW(LinearSarsa(0, 3, {}), std::invalid_argument);
  EXPECT_THROW(LinearSarsa(4, 0, {}), std::invalid_argument);
  EXPECT_THROW(LinearSarsa(4, 3, SarsaParams{0.0, 0.9, 0.1, 0.0}), std::invalid_argument);
  EXPECT_THROW(LinearSarsa(4, 3, SarsaParams{0.1, 1.5, 0.1, 0.0}), std::invalid_argument);
  EXPECT_THROW(LinearSarsa(4, 3, SarsaParams{0.1, 0.9, -0.1, 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace icosa::coordination::learners
