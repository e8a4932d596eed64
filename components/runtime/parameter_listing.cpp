#include "components/runtime/parameter_listing.hpp"

#include <memory>

#include "components/runtime/clock.hpp"

namespace icosa::components::runtime {

std::vector<sim::config::ParameterInfo> describe_component_parameters(
    const ComponentRegistry& registry, const std::string& type) {
  ComponentPtr component =
      registry.create(ComponentContext{type, type, nullptr, std::make_shared<WallClock>(), true});
  Parameters params = Parameters::describing();
  try {
    component->configure(params);
  } catch (const sim::config::ParametersDeclared&) {
    // the declarations are over: what was recorded is the listing
  }
  return params.declared();
}

}  // namespace icosa::components::runtime
