#pragma once

// A stateless action-value learner (the agents of the bar and abstract multi-robot
// problems): Q(a) += alpha (r - Q(a)) after each one-shot decision, epsilon-greedy choice.

#include <cstddef>
#include <random>
#include <vector>

namespace icosa::coordination::stateless {

struct ActionValueParams {
  double alpha = 0.1;      // step size
  double epsilon = 0.1;    // exploration probability
  double initial_q = 0.0;  // Q of every action before learning
};

class ActionValueLearner {
 public:
  // Throws std::invalid_argument for no actions or alpha/epsilon outside [0, 1].
  ActionValueLearner(std::size_t actions, ActionValueParams params);

  std::size_t actions() const { return q_.size(); }
  double q(std::size_t action) const { return q_[action]; }
  const ActionValueParams& params() const { return params_; }
  void set_epsilon(double epsilon);

  // The highest-Q action; ties go to a random one of them.
  std::size_t greedy(std::mt19937_64& rng) const;
  // With probability epsilon a uniformly random action, else greedy(rng).
  std::size_t choose(std::mt19937_64& rng) const;
  void update(std::size_t action, double reward);

 private:
  ActionValueParams params_;
  std::vector<double> q_;
};

}  // namespace icosa::coordination::stateless
