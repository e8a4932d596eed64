#include "coordination/stateless/stateless_experiments.hpp"

#include "coordination/experiments/experiment_kind.hpp"
#include "coordination/stateless/abstract_experiment.hpp"
#include "coordination/stateless/bar_experiment.hpp"
#include "coordination/stateless/stochastic_experiment.hpp"

namespace icosa::coordination::stateless {

void register_stateless_experiments() {
  register_experiment_kind("bar_ris", make_bar_experiment);
  register_experiment_kind("abstract_ris", make_abstract_experiment);
  register_experiment_kind("stochastic_ris", make_stochastic_experiment);
}

}  // namespace icosa::coordination::stateless
