#pragma once

#include "components/runtime/component_registry.hpp"

namespace icosa::components {

// Registers every component type that ships with icosa.
void register_builtin_components(runtime::ComponentRegistry& registry);

}  // namespace icosa::components
