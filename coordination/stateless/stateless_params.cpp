#include "coordination/stateless/stateless_params.hpp"

namespace icosa::coordination {

std::size_t read_count(const config::YamlField& params, const std::string& key,
                       std::size_t fallback, std::size_t minimum) {
  const auto field = params.child(key);
  if (!field.defined()) return fallback;
  const auto value = field.as<std::int64_t>();
  if (value < static_cast<std::int64_t>(minimum)) {
    field.fail("must be at least " + std::to_string(minimum) + ", got " + std::to_string(value));
  }
  return static_cast<std::size_t>(value);
}

double read_positive(const config::YamlField& params, const std::string& key, double fallback) {
  const auto field = params.child(key);
  if (!field.defined()) return fallback;
  const auto value = field.as<double>();
  if (!(value > 0.0)) field.fail("must be positive");
  return value;
}

double read_fraction(const config::YamlField& params, const std::string& key, double fallback) {
  const auto field = params.child(key);
  if (!field.defined()) return fallback;
  const auto value = field.as<double>();
  if (!(value >= 0.0 && value <= 1.0)) field.fail("must be in [0, 1]");
  return value;
}

double read_number(const config::YamlField& params, const std::string& key, double fallback) {
  const auto field = params.child(key);
  return field.defined() ? field.as<double>() : fallback;
}

ActionValueParams read_action_value_params(const config::YamlField& params) {
  ActionValueParams p;
  p.alpha = read_fraction(params, "alpha", p.alpha);
  p.epsilon = read_fraction(params, "epsilon", p.epsilon);
  p.initial_q = read_number(params, "initial_q", p.initial_q);
  return p;
}

}  // namespace icosa::coordination
