#include "coordination/builtin_experiments.hpp"

#include "coordination/rolling/rolling_experiments.hpp"
#include "coordination/stateless/stateless_experiments.hpp"

namespace icosa::coordination {

void register_coordination_experiments() {
  register_stateless_experiments();
  register_rolling_experiments();
}

}  // namespace icosa::coordination
