#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "components/runtime/component_registry.hpp"
#include "components/runtime/container_config.hpp"
#include "sim/config/user_error.hpp"

namespace icosa::components::runtime {

// A plugin that cannot be used: missing library, missing registration function, another ABI,
// or a component type name that is already taken. The message is one line naming the library.
using PluginError = sim::config::UserErrorKind<struct PluginErrorTag>;

// Loads `library` (see plugin.hpp) and lets it add its component types to `registry`; returns
// the names it added. A path without '/' is searched as dlopen does (LD_LIBRARY_PATH, ...).
// The library stays loaded for the rest of the process: its components' code lives in it.
std::vector<std::string> load_component_plugin(const std::filesystem::path& library,
                                               ComponentRegistry& registry);

// Loads every plugin a container file lists; a failure is a sim::config::ConfigError naming the
// file, line and `plugins[i]` entry.
void load_plugins(const ContainerConfig& config, ComponentRegistry& registry);

}  // namespace icosa::components::runtime
