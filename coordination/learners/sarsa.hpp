#pragma once

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <random>
#include <span>
#include <vector>

namespace icosa::coordination::learners {

// alpha: step size per state (split evenly over the active features, the usual choice for
// tile coding: Sutton & Barto eq. 9.7 with alpha / active features); gamma: discount;
// epsilon: exploration probability of choose(); initial_q: the value of every (s, a)
// before learning (a constant added to the linear sum, so it is the same for any number of
// active features).
struct SarsaParams {
  double alpha = 0.1, gamma = 0.9, epsilon = 0.1, initial_q = 0.0;
};

// Linear SARSA(0) on binary features (tile coding):
//   Q(s, a) = initial_q + sum_{f active in s} w[f][a]
//   w[f][a] += alpha / |s| * (r + gamma Q(s', a') - Q(s, a))   for the features f of s
// (dissertation section 2.2.1), with epsilon-greedy action selection.
class LinearSarsa {
 public:
  static constexpr int kMaxActions = 64;

  // Throws std::invalid_argument for no features, actions outside [1, kMaxActions] or
  // parameters outside alpha in (0, 1], gamma in [0, 1], epsilon in [0, 1].
  LinearSarsa(std::size_t feature_count, int actions, SarsaParams params);

  std::size_t feature_count() const { return feature_count_; }
  int actions() const { return actions_; }
  const SarsaParams& params() const { return params_; }
  // Exploration can decay during learning (clamped into [0, 1]).
  void set_epsilon(double epsilon);

  double q(std::span<const std::uint32_t> features, int action) const;
  // Q of every action at once into out[0, actions()).
  void q_all(std::span<const std::uint32_t> features, std::span<double> out) const;
  // The action with the highest Q; ties go to the lowest index (deterministic).
  int greedy(std::span<const std::uint32_t> features) const;
  double max_q(std::span<const std::uint32_t> features) const;
  // Epsilon-greedy: with probability epsilon an action uniformly at random, else a greedy
  // action with ties broken uniformly at random.
  int choose(std::span<const std::uint32_t> features, std::mt19937_64& rng) const;

  // SARSA(0) toward r + gamma Q(s', a').
  void update(std::span<const std::uint32_t> f, int a, double reward,
              std::span<const std::uint32_t> f_next, int a_next);
  // The last step of an episode: toward r alone.
  void update_terminal(std::span<const std::uint32_t> f, int a, double reward);

  // Weight of feature f and action a (w[f * actions + a]).
  std::span<const double> weights() const { return weights_; }
  std::span<double> weights() { return weights_; }

  // {"kind": "linear_sarsa", "features", "actions", "params": {...}, "weights": [...]};
  // doubles are written so that they read back bit for bit.
  nlohmann::json to_json() const;
  // Throws std::invalid_argument on a malformed object.
  static LinearSarsa from_json(const nlohmann::json& json);

 private:
  void step_toward(std::span<const std::uint32_t> f, int a, double target);

  std::size_t feature_count_;
  int actions_;
  SarsaParams params_;
  std::vector<double> weights_;
};

}  // namespace icosa::coordination::learners
