#include "components/runtime/plugin_loader.hpp"

#include <dlfcn.h>

#include <set>

#include "components/runtime/plugin.hpp"

namespace icosa::components::runtime {
namespace {

std::string last_dl_error() {
  const char* error = dlerror();
  return error == nullptr ? "unknown error" : error;
}

}  // namespace

std::vector<std::string> load_component_plugin(const std::filesystem::path& library,
                                               ComponentRegistry& registry) {
  const std::string name = library.string();
  const bool searched = name.find('/') == std::string::npos;
  if (!searched && !std::filesystem::exists(library)) {
    throw PluginError("plugin " + name + ": no such file");
  }
  // RTLD_LOCAL: two plugins' own helpers never collide; they share icosa's libraries.
  void* handle = dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) throw PluginError("plugin " + name + ": cannot load: " + last_dl_error());

  using AbiFunction = int (*)();
  using RegisterFunction = void (*)(ComponentRegistry&);
  auto abi = reinterpret_cast<AbiFunction>(dlsym(handle, "icosa_plugin_abi_version"));
  auto register_components =
      reinterpret_cast<RegisterFunction>(dlsym(handle, "icosa_register_components"));
  if (abi == nullptr || register_components == nullptr) {
    dlclose(handle);
    throw PluginError("plugin " + name +
                      ": no icosa_register_components (define it with ICOSA_COMPONENT_PLUGIN "
                      "from components/runtime/plugin.hpp)");
  }
  if (const int found = abi(); found != kPluginAbiVersion) {
    dlclose(handle);
    throw PluginError("plugin " + name + ": built for plugin ABI " + std::to_string(found) +
                      ", this icosa has ABI " + std::to_string(kPluginAbiVersion) +
                      " (rebuild the plugin against this icosa)");
  }

  std::set<std::string> before;
  for (const auto& [type, entry] : registry.entries()) before.insert(type);
  // Types added from here on are this plugin's, until the scope ends (also by a throw).
  struct OriginScope {
    ComponentRegistry& registry;
    ~OriginScope() { registry.set_origin("built-in"); }
  } scope{registry};
  registry.set_origin("plugin " + name);
  try {
    register_components(registry);
  } catch (const DuplicateComponentError& error) {
    throw PluginError(error.what());  // It names the plugin already.
  } catch (const std::exception& error) {
    throw PluginError("plugin " + name + ": registration failed: " + error.what());
  }
  std::vector<std::string> added;
  for (const auto& [type, entry] : registry.entries()) {
    if (before.count(type) == 0) added.push_back(type);
  }
  return added;  // The handle is kept open on purpose (see the header).
}

void load_plugins(const ContainerConfig& config, ComponentRegistry& registry) {
  for (const PluginEntry& plugin : config.plugins) {
    try {
      load_component_plugin(plugin.library, registry);
    } catch (const PluginError& error) {
      plugin.field.fail(error.what());
    }
  }
}

}  // namespace icosa::components::runtime
