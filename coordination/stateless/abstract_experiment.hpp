#pragma once

// Figure 6.5: the abstract multi-robot problem (kind "abstract_ris"). Every episode each
// agent picks a cell of the location grid and stands at its centre (one-shot, no state);
// G is eq. 6.1. Stateless action-value learners, one action per cell.
// params: those of RisExperiment and read_poi_setup (poi_setup.hpp), plus
//   agents, alpha, epsilon, epsilon_decay, initial_q
// The locations of the RIS are the same cells: with agents at cell centres D on the RIS is
// exactly the full D.

#include <memory>

#include "coordination/experiments/experiment_kind.hpp"

namespace icosa::coordination::stateless {

std::unique_ptr<experiments::ExperimentKind> make_abstract_experiment(
    const sim::config::YamlField& params);

}  // namespace icosa::coordination::stateless
