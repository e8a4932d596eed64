#pragma once

#include <gtest/gtest.h>

#include <string>

#include "components/builtin_components.hpp"
#include "components/runtime/container.hpp"

namespace icosa::testing {

// A container file given as text, on the domain CTest gave this binary.
inline components::runtime::ContainerConfig container_config(
    const std::string& yaml, const std::string& label = "mission.yaml") {
  components::runtime::ContainerConfig config =
      components::runtime::parse_container_config(sim::config::YamlField::load_string(yaml, label));
  config.participant = components::runtime::apply_environment(config.participant);
  return config;
}

inline components::runtime::ComponentRegistry builtin_registry() {
  components::runtime::ComponentRegistry registry;
  components::register_builtin_components(registry);
  return registry;
}

// Configuring the container file `yaml` must fail with a ConfigError that names `field`.
inline void expect_configure_error(const std::string& yaml, const std::string& field,
                                   const std::string& why) {
  components::runtime::Container container(container_config(yaml), builtin_registry());
  try {
    container.configure();
    ADD_FAILURE() << why;
  } catch (const sim::config::ConfigError& error) {
    EXPECT_NE(std::string(error.what()).find(field), std::string::npos) << error.what();
  }
}

}  // namespace icosa::testing
