#include "coordination/stateless/action_value_learner.hpp"

#include <stdexcept>

namespace icosa::coordination::stateless {

ActionValueLearner::ActionValueLearner(std::size_t actions, ActionValueParams params)
    : params_(params), q_(actions, params.initial_q) {
  if (actions == 0) throw std::invalid_argument("ActionValueLearner: needs at least one action");
  if (!(params.alpha >= 0.0 && params.alpha <= 1.0)) {
    throw std::invalid_argument("ActionValueLearner: alpha must be in [0, 1]");
  }
  set_epsilon(params.epsilon);
}

void ActionValueLearner::set_epsilon(double epsilon) {
  if (!(epsilon >= 0.0 && epsilon <= 1.0)) {
    throw std::invalid_argument("ActionValueLearner: epsilon must be in [0, 1]");
  }
  params_.epsilon = epsilon;
}

std::size_t ActionValueLearner::greedy(std::mt19937_64& rng) const {
  std::size_t best = 0, ties = 0;
  for (std::size_t a = 0; a < q_.size(); ++a) {
    if (q_[a] > q_[best]) {
      best = a;
      ties = 1;
    } else if (q_[a] == q_[best]) {
      // Reservoir sampling over the tied actions: each is kept with probability 1/ties.
      ++ties;
      if (ties > 1 && std::uniform_int_distribution<std::size_t>(0, ties - 1)(rng) == 0) best = a;
    }
  }
  return best;
}

std::size_t ActionValueLearner::choose(std::mt19937_64& rng) const {
  if (params_.epsilon > 0.0 &&
      std::uniform_real_distribution<double>(0.0, 1.0)(rng) < params_.epsilon) {
    return std::uniform_int_distribution<std::size_t>(0, q_.size() - 1)(rng);
  }
  return greedy(rng);
}

void ActionValueLearner::update(std::size_t action, double reward) {
  q_[action] += params_.alpha * (reward - q_[action]);
}

}  // namespace icosa::coordination::stateless
