#include "sim/config/yaml_bounds.hpp"

#include <utility>
#include <vector>

#include "sim/config/config_error.hpp"
#include "sim/config/yaml_field.hpp"

namespace icosa::sim::config {
namespace {

ConfigLocation location_of(const YAML::Node& node, const std::string& file) {
  return YamlField(node, file, "").location();
}

}  // namespace

void check_yaml_size(const std::string& text, const std::string& file, const YamlLimits& limits) {
  if (text.size() > limits.max_bytes) {
    throw ConfigError(file + ": " + std::to_string(text.size()) + " bytes is more than a YAML " +
                      "file may hold (" + std::to_string(limits.max_bytes) + "); refusing it");
  }
}

void check_yaml_tree(const YAML::Node& root, const std::string& file, const YamlLimits& limits) {
  // Counted when a node is queued, not when it is visited: a list of a million aliases to a
  // large list must fail after max_nodes queued nodes, not after queueing them all.
  std::vector<std::pair<YAML::Node, int>> pending{{root, 0}};
  std::size_t counted = 1;
  const auto queue = [&](const YAML::Node& node, int depth) {
    if (++counted > limits.max_nodes) {
      throw ConfigError(location_of(node, file),
                        "the YAML expands to more than " + std::to_string(limits.max_nodes) +
                            " nodes (aliases counted where they are used); refusing it");
    }
    pending.emplace_back(node, depth);
  };
  while (!pending.empty()) {
    auto [node, depth] = std::move(pending.back());
    pending.pop_back();
    if (!node.IsMap() && !node.IsSequence()) continue;
    if (depth >= limits.max_depth) {
      throw ConfigError(location_of(node, file), "the YAML nests deeper than " +
                                                     std::to_string(limits.max_depth) +
                                                     " levels; refusing it");
    }
    const bool map = node.IsMap();
    for (const auto& entry : node) {
      if (map) {
        queue(entry.first, depth + 1);
        queue(entry.second, depth + 1);
      } else {
        queue(entry, depth + 1);
      }
    }
  }
}

}  // namespace icosa::sim::config
