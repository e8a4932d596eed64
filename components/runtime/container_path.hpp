#pragma once

#include <filesystem>

#include "sim/config/yaml_field.hpp"

namespace icosa::components::runtime {

// The one rule for a path written in a container (mission) file, whether in `plugins:`,
// `security: {dir:}` or a component's file parameter (world_file, policy_file):
//   - an absolute path is itself;
//   - `$(icosa_config)/rest` is `rest` under the shipped config directory (the source tree's
//     config/ in a build, `<prefix>/share/icosa/config` installed, $ICOSA_CONFIG_DIR when set),
//     so a mission names shipped worlds and policies from wherever it is copied or run;
//   - any other relative path is relative to the folder of the file that names it, never to
//     the current directory, so a mission runs the same from every folder.
// An empty path or an unknown `$(...)` is a sim::config::ConfigError naming the field.
std::filesystem::path resolve_container_path(const sim::config::YamlField& field);

// The name of the one substitution, as written in files: "$(icosa_config)".
inline constexpr const char* kConfigSubstitution = "$(icosa_config)";

}  // namespace icosa::components::runtime
