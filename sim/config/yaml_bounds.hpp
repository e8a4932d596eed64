#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>

namespace icosa::sim::config {

// What a user's YAML file may hold before anything reads it. Aliases share nodes in
// yaml-cpp, so a 350-byte file of nested anchors is a small graph that any walk (a
// fingerprint, a copy, a conversion) expands into billions of nodes: the tree is counted with
// aliases expanded, within a budget, so the check itself stays cheap. The limits are far
// above any real file (icosa's largest YAML has a few hundred nodes and 6 levels).
struct YamlLimits {
  std::size_t max_bytes = 4u << 20;  // yaml-cpp needs about 100x a file's size in memory
  std::size_t max_nodes = 200'000;   // keys, values and list items, aliases expanded
  int max_depth = 64;                // nesting of maps and lists
};

// Throws ConfigError ("file: ...", with the line where a limit was crossed) when the text is
// larger than max_bytes.
void check_yaml_size(const std::string& text, const std::string& file,
                     const YamlLimits& limits = {});
// Throws ConfigError when the tree, aliases expanded, is larger or deeper than the limits (a
// self-referencing alias is caught by the same bounds).
void check_yaml_tree(const YAML::Node& root, const std::string& file,
                     const YamlLimits& limits = {});

}  // namespace icosa::sim::config
