#pragma once

#include <string>

#include "components/builtin_components.hpp"
#include "components/runtime/container.hpp"

namespace icosa::testing {

// A container file given as text, on the domain CTest gave this binary.
inline runtime::ContainerConfig container_config(const std::string& yaml,
                                                 const std::string& label = "mission.yaml") {
  runtime::ContainerConfig config =
      runtime::parse_container_config(config::YamlField::load_string(yaml, label));
  config.participant = runtime::apply_environment(config.participant);
  return config;
}

inline runtime::ComponentRegistry builtin_registry() {
  runtime::ComponentRegistry registry;
  components::register_builtin_components(registry);
  return registry;
}

}  // namespace icosa::testing
