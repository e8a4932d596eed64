#pragma once

// Reading the numeric params of the stateless experiments with file:line:field errors.

#include <cstddef>
#include <string>

#include "coordination/stateless/action_value_learner.hpp"
#include "sim/config/yaml_field.hpp"

namespace icosa::coordination {

// params.key as an integer >= minimum (default when absent).
std::size_t read_count(const config::YamlField& params, const std::string& key,
                       std::size_t fallback, std::size_t minimum);
// params.key as a number > 0.
double read_positive(const config::YamlField& params, const std::string& key, double fallback);
// params.key as a number in [0, 1].
double read_fraction(const config::YamlField& params, const std::string& key, double fallback);
// params.key as any number.
double read_number(const config::YamlField& params, const std::string& key, double fallback);
// alpha, epsilon, initial_q.
ActionValueParams read_action_value_params(const config::YamlField& params);

}  // namespace icosa::coordination
