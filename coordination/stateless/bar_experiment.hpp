#pragma once

// Figure 6.3: the bar problem with stateless action-value learners (kind "bar_ris").
// params (besides those of RisExperiment):
//   agents, days, capacity           the problem (G = sum_d x_d e^(-x_d/c))
//   alpha, epsilon, epsilon_decay    the learners (epsilon *= decay after every week)
// The locations are the days; RIS(day) is discovered by Algorithm 4 for D (the day itself).

#include <memory>

#include "coordination/experiments/experiment_kind.hpp"

namespace icosa::coordination::stateless {

std::unique_ptr<experiments::ExperimentKind> make_bar_experiment(
    const sim::config::YamlField& params);

}  // namespace icosa::coordination::stateless
