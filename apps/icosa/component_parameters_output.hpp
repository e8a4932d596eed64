#pragma once

#include <string>

#include "components/runtime/component_registry.hpp"

namespace icosa::cli {

// `icosa components --params TYPE [--json]`: each parameter component type TYPE declares (key,
// type, default, range, required, description), as runtime::describe_component_parameters
// finds them. An unknown type is a one-line error listing the known ones.
void print_component_parameters(const runtime::ComponentRegistry& registry, const std::string& type,
                                bool json);

}  // namespace icosa::cli
