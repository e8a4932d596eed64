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

namespace icosa::components::runtime {

// Bumped whenever Component, ComponentContext or ComponentRegistry change layout or names
// (2: issue 23 moved them from icosa::runtime to icosa::components::runtime).
inline constexpr int kPluginAbiVersion = 2;

}  // namespace icosa::components::runtime

#define ICOSA_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))

#define ICOSA_COMPONENT_PLUGIN(registry)                    \
  ICOSA_PLUGIN_EXPORT int icosa_plugin_abi_version() {      \
    return ::icosa::components::runtime::kPluginAbiVersion; \
  }                                                         \
  ICOSA_PLUGIN_EXPORT void icosa_register_components(       \
      ::icosa::components::runtime::ComponentRegistry& registry)
