#include "coordination/learners/sarsa.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace icosa::coordination::learners {

LinearSarsa::LinearSarsa(std::size_t feature_count, int actions, SarsaParams params)
    : feature_count_(feature_count), actions_(actions), params_(params) {
  if (feature_count_ == 0) throw std::invalid_argument("sarsa: no features");
  if (actions_ < 1 || actions_ > kMaxActions) {
    throw std::invalid_argument("sarsa: actions must be in [1, " + std::to_string(kMaxActions) +
                                "], not " + std::to_string(actions_));
  }
  if (!(params_.alpha > 0.0 && params_.alpha <= 1.0)) {
    throw std::invalid_argument("sarsa: alpha must be in (0, 1]");
  }
  if (!(params_.gamma >= 0.0 && params_.gamma <= 1.0)) {
    throw std::invalid_argument("sarsa: gamma must be in [0, 1]");
  }
  if (!(params_.epsilon >= 0.0 && params_.epsilon <= 1.0)) {
    throw std::invalid_argument("sarsa: epsilon must be in [0, 1]");
  }
  if (!std::isfinite(params_.initial_q)) throw std::invalid_argument("sarsa: initial_q not finite");
  weights_.assign(feature_count_ * static_cast<std::size_t>(actions_), 0.0);
}

void LinearSarsa::set_epsilon(double epsilon) { params_.epsilon = std::clamp(epsilon, 0.0, 1.0); }

double LinearSarsa::q(std::span<const std::uint32_t> features, int action) const {
  double sum = params_.initial_q;
  const std::size_t a = static_cast<std::size_t>(action);
  const std::size_t stride = static_cast<std::size_t>(actions_);
  for (std::uint32_t f : features) sum += weights_[f * stride + a];
  return sum;
}

void LinearSarsa::q_all(std::span<const std::uint32_t> features, std::span<double> out) const {
  const std::size_t stride = static_cast<std::size_t>(actions_);
  if (stride == 3) {  // the rolling domains' turn left / straight / right, unrolled
    double q0 = params_.initial_q, q1 = q0, q2 = q0;
    for (std::uint32_t f : features) {
      const double* w = weights_.data() + std::size_t{f} * 3;
      q0 += w[0];
      q1 += w[1];
      q2 += w[2];
    }
    out[0] = q0;
    out[1] = q1;
    out[2] = q2;
    return;
  }
  for (std::size_t a = 0; a < stride; ++a) out[a] = params_.initial_q;
  for (std::uint32_t f : features) {
    const double* w = weights_.data() + f * stride;
    for (std::size_t a = 0; a < stride; ++a) out[a] += w[a];
  }
}

int LinearSarsa::greedy(std::span<const std::uint32_t> features) const {
  std::array<double, kMaxActions> values;
  q_all(features, values);
  int best = 0;
  for (int a = 1; a < actions_; ++a) {
    if (values[static_cast<std::size_t>(a)] > values[static_cast<std::size_t>(best)]) best = a;
  }
  return best;
}

double LinearSarsa::max_q(std::span<const std::uint32_t> features) const {
  std::array<double, kMaxActions> values;
  q_all(features, values);
  double best = values[0];
  for (int a = 1; a < actions_; ++a) best = std::max(best, values[static_cast<std::size_t>(a)]);
  return best;
}

int LinearSarsa::choose(std::span<const std::uint32_t> features, std::mt19937_64& rng) const {
  if (params_.epsilon > 0.0 &&
      std::uniform_real_distribution<double>(0.0, 1.0)(rng) < params_.epsilon) {
    return std::uniform_int_distribution<int>(0, actions_ - 1)(rng);
  }
  std::array<double, kMaxActions> values;
  q_all(features, values);
  double best = values[0];
  for (int a = 1; a < actions_; ++a) best = std::max(best, values[static_cast<std::size_t>(a)]);
  std::array<int, kMaxActions> ties;
  int count = 0;
  for (int a = 0; a < actions_; ++a) {
    if (values[static_cast<std::size_t>(a)] == best) ties[static_cast<std::size_t>(count++)] = a;
  }
  if (count == 1) return ties[0];
  return ties[static_cast<std::size_t>(std::uniform_int_distribution<int>(0, count - 1)(rng))];
}

void LinearSarsa::step_toward(std::span<const std::uint32_t> f, int a, double target) {
  if (f.empty()) return;
  const double step = params_.alpha / static_cast<double>(f.size()) * (target - q(f, a));
  const std::size_t stride = static_cast<std::size_t>(actions_);
  for (std::uint32_t feature : f) weights_[feature * stride + static_cast<std::size_t>(a)] += step;
}

void LinearSarsa::update(std::span<const std::uint32_t> f, int a, double reward,
                         std::span<const std::uint32_t> f_next, int a_next) {
  step_toward(f, a, reward + params_.gamma * q(f_next, a_next));
}

void LinearSarsa::update_terminal(std::span<const std::uint32_t> f, int a, double reward) {
  step_toward(f, a, reward);
}

nlohmann::json LinearSarsa::to_json() const {
  return {{"kind", "linear_sarsa"},
          {"features", feature_count_},
          {"actions", actions_},
          {"params",
           {{"alpha", params_.alpha},
            {"gamma", params_.gamma},
            {"epsilon", params_.epsilon},
            {"initial_q", params_.initial_q}}},
          {"weights", weights_}};
}

LinearSarsa LinearSarsa::from_json(const nlohmann::json& json) {
  try {
    if (json.at("kind").get<std::string>() != "linear_sarsa") {
      throw std::invalid_argument("sarsa: kind is not linear_sarsa");
    }
    const auto& p = json.at("params");
    SarsaParams params{p.at("alpha").get<double>(), p.at("gamma").get<double>(),
                       p.at("epsilon").get<double>(), p.at("initial_q").get<double>()};
    LinearSarsa sarsa(json.at("features").get<std::size_t>(), json.at("actions").get<int>(),
                      params);
    const auto& weights = json.at("weights");
    if (!weights.is_array() || weights.size() != sarsa.weights_.size()) {
      throw std::invalid_argument("sarsa: expected " + std::to_string(sarsa.weights_.size()) +
                                  " weights");
    }
    for (std::size_t i = 0; i < weights.size(); ++i) sarsa.weights_[i] = weights[i].get<double>();
    return sarsa;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("sarsa: ") + e.what());
  }
}

}  // namespace icosa::coordination::learners
