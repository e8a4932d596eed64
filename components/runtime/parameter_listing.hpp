#pragma once

#include <string>
#include <vector>

#include "components/runtime/component_registry.hpp"
#include "sim/config/parameter_reader.hpp"

namespace icosa::components::runtime {

// The parameters a registered component type declares, as `ros2 param describe` lists them:
// an instance (no participant) is configured with a describing reader, which records each
// parameter and returns its default, until the component creates its first publisher,
// subscription or timer, or needs a file it must load (require_input_file). So parameters
// read only after that point, or only when a file or another parameter says so, are not
// listed. An unknown type is an UnknownComponentError listing the known ones.
std::vector<sim::config::ParameterInfo> describe_component_parameters(
    const ComponentRegistry& registry, const std::string& type);

}  // namespace icosa::components::runtime
