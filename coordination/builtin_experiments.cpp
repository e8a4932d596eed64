#include "coordination/builtin_experiments.hpp"

#include "coordination/helm/helm_experiments.hpp"
#include "coordination/stateless/stateless_experiments.hpp"

namespace icosa::coordination {

void register_coordination_experiments() {
  stateless::register_stateless_experiments();
  helm::register_helm_experiments();
}

}  // namespace icosa::coordination
