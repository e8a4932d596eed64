#pragma once

// Reading the params of the stateless experiments through the one parameter reader.

#include <cstddef>
#include <memory>
#include <string>

#include "coordination/experiments/experiment_kind.hpp"
#include "coordination/stateless/action_value_learner.hpp"
#include "sim/config/parameter_reader.hpp"

namespace icosa::coordination::stateless {

// params.key as a count of at least `minimum` (default when absent).
std::size_t read_count(sim::config::ParameterReader& params, const std::string& key,
                       std::size_t fallback, std::size_t minimum);
// alpha, epsilon (in [0, 1]), initial_q.
ActionValueParams read_action_value_params(sim::config::ParameterReader& params);

// A `Kind` built from `params` by its constructor, which reads every key it knows; a key it did
// not read is refused (a typo), with the closest known key.
template <class Kind>
std::unique_ptr<experiments::ExperimentKind> read_experiment(const sim::config::YamlField& params) {
  sim::config::ParameterReader reader(params);
  auto kind = std::make_unique<Kind>(reader);
  reader.reject_unread("this experiment");
  return kind;
}

}  // namespace icosa::coordination::stateless
