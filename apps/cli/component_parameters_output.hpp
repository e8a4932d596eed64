#pragma once

#include <string>

#include "components/runtime/component_registry.hpp"

namespace icosa::apps::cli {

// `icosa components --params TYPE [--json]`: each parameter component type TYPE declares (key,
// type, default, range, required, description), as
// components::runtime::describe_component_parameters finds them. An unknown type is a one-line
// error listing the known ones.
void print_component_parameters(const components::runtime::ComponentRegistry& registry,
                                const std::string& type, bool json);

}  // namespace icosa::apps::cli
