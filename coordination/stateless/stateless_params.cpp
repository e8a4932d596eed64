#include "coordination/stateless/stateless_params.hpp"

namespace icosa::coordination::stateless {

std::size_t read_count(sim::config::ParameterReader& params, const std::string& key,
                       std::size_t fallback, std::size_t minimum) {
  return static_cast<std::size_t>(params.get_at_least<std::int64_t>(
      key, static_cast<std::int64_t>(fallback), static_cast<std::int64_t>(minimum)));
}

ActionValueParams read_action_value_params(sim::config::ParameterReader& params) {
  ActionValueParams p;
  p.alpha = params.get_in_range("alpha", p.alpha, 0.0, 1.0);
  p.epsilon = params.get_in_range("epsilon", p.epsilon, 0.0, 1.0);
  p.initial_q = params.get("initial_q", p.initial_q);
  return p;
}

}  // namespace icosa::coordination::stateless
