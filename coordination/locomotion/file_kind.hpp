#pragma once

#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>

#include "sim/config/yaml_field.hpp"

namespace icosa::coordination::locomotion {

// The `kind:` of a YAML file (a policy, an experiment): what decides how the rest is read. A
// file without one is a sim::config::ConfigError naming it and `known_kinds` ("openloop or
// flop_roll").
std::string kind_of_file(const std::filesystem::path& file, const std::string& known_kinds);

// How a locomotion policy file (openloop, flop_roll) starts: a YAML mapping with no key outside
// `keys`, `kind: <kind>`, and the model it was learned on (required); ConfigErrors name file,
// line and field.
struct PolicyYaml {
  sim::config::YamlField root;
  std::string model;
};
PolicyYaml read_policy_yaml(const std::filesystem::path& file, const std::string& kind,
                            std::initializer_list<std::string_view> keys);

}  // namespace icosa::coordination::locomotion
