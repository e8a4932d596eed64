#pragma once

#include <filesystem>
#include <string>

namespace icosa::locomotion {

// The `kind:` of a YAML file (a policy, an experiment): what decides how the rest is read. A
// file without one is a config::ConfigError naming it and `known_kinds` ("openloop or
// flop_roll").
std::string kind_of_file(const std::filesystem::path& file, const std::string& known_kinds);

}  // namespace icosa::locomotion
