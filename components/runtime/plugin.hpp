#pragma once

// The contract of a component plugin: a shared library that `icosa run` loads when a
// container file lists it under `plugins:`. It defines one registration function with
//
//   ICOSA_COMPONENT_PLUGIN(registry) {
//     registry.add<SpeedWatcher>("speed_watcher", "warns when a robot rolls too fast");
//   }
//
// which adds its component types to the host's registry. The macro also exports the plugin
// ABI version the library was built against; the loader refuses a mismatch.

#include "components/runtime/component_registry.hpp"

namespace icosa::runtime {

// Bumped whenever Component, ComponentContext or ComponentRegistry change layout.
inline constexpr int kPluginAbiVersion = 1;

}  // namespace icosa::runtime

#define ICOSA_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))

#define ICOSA_COMPONENT_PLUGIN(registry)               \
  ICOSA_PLUGIN_EXPORT int icosa_plugin_abi_version() { \
    return ::icosa::runtime::kPluginAbiVersion;        \
  }                                                    \
  ICOSA_PLUGIN_EXPORT void icosa_register_components(::icosa::runtime::ComponentRegistry& registry)
