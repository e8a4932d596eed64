#pragma once

// Registers the RIS experiment kinds of section 6.1.4 with the experiment runner:
//   bar_ris         Figure 6.3 (bar_experiment.hpp)
//   abstract_ris    Figure 6.5 (abstract_experiment.hpp)
//   stochastic_ris  Figure 6.6 (stochastic_experiment.hpp)

namespace icosa::coordination::stateless {

void register_stateless_experiments();

}  // namespace icosa::coordination::stateless
