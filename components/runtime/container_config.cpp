#include "components/runtime/container_config.hpp"

#include <set>

namespace icosa::runtime {

ContainerConfig load_container_config(const std::filesystem::path& file) {
  return parse_container_config(config::YamlField::load_file(file));
}

ContainerConfig parse_container_config(const config::YamlField& root) {
  if (!root.defined()) root.fail("the file is empty; it needs a 'components:' list");
  root.expect_keys({"domain_id", "partitions", "clock", "security", "plugins", "components"});

  ContainerConfig config;
  config.file = root.file();
  if (const auto field = root.child("domain_id"); field.defined()) {
    config.participant.domain_id = field.as<int>();
    config.participant.domain_id_source = root.file();
    if (config.participant.domain_id < 0 || config.participant.domain_id > kMaxDomainId) {
      field.fail("domain id " + std::to_string(config.participant.domain_id) +
                 " is out of range: use 0-" + std::to_string(kMaxDomainId));
    }
  }
  if (const auto field = root.child("partitions"); field.defined()) {
    config.participant.partitions = field.as<std::vector<std::string>>();
  }
  if (const auto field = root.child("security"); field.defined()) {
    field.expect_keys({"dir", "identity"});
    const auto dir = field.child("dir");
    const auto identity = field.child("identity");
    if (!dir.defined() || !identity.defined()) {
      field.fail("security needs 'dir:' (from `icosa security init`) and 'identity:'");
    }
    std::filesystem::path path = dir.as<std::string>();
    if (path.is_relative()) path = std::filesystem::path(root.file()).parent_path() / path;
    config.participant.security =
        SecurityConfig{path.string(), identity.as<std::string>(), root.file()};
  }
  if (const auto field = root.child("clock"); field.defined()) {
    const auto value = field.as<std::string>();
    if (value == "wall") {
      config.clock = ClockSource::wall;
    } else if (value == "sim") {
      config.clock = ClockSource::sim;
    } else {
      field.fail("unknown clock '" + value + "' (expected wall or sim)");
    }
  }

  if (const auto list = root.child("plugins"); list.defined()) {
    list.expect_sequence();
    const std::filesystem::path folder = std::filesystem::path(root.file()).parent_path();
    std::set<std::filesystem::path> seen;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const config::YamlField item = list.item(i);
      std::filesystem::path library = item.as<std::string>();
      if (library.empty()) item.fail("empty plugin path");
      // A bare name ("libx.so") is searched like dlopen does; a path is the file's own.
      if (library.has_parent_path() && library.is_relative()) library = folder / library;
      if (!seen.insert(library.lexically_normal()).second) {
        item.fail("plugin " + library.string() + " is listed twice");
      }
      config.plugins.push_back(PluginEntry{library, item});
    }
  }

  const config::YamlField list = root.child("components");
  if (!list.defined()) root.fail("missing 'components:' list");
  list.expect_sequence();
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const config::YamlField entry = list.item(i);
    entry.expect_keys({"type", "name", "params"});
    const config::YamlField type = entry.child("type");
    if (!type.defined()) entry.fail("missing 'type:' (the component type to host)");
    ComponentEntry component{type.as<std::string>(), "", type, entry.child("params")};
    const config::YamlField name = entry.child("name");
    component.name = name.defined() ? name.as<std::string>() : component.type;
    if (!names.insert(component.name).second) {
      (name.defined() ? name : type)
          .fail("duplicate component name '" + component.name + "' (give each a unique name:)");
    }
    if (component.params.defined()) component.params.expect_map();
    config.components.push_back(std::move(component));
  }
  return config;
}

}  // namespace icosa::runtime
