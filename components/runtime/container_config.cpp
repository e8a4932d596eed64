#include "components/runtime/container_config.hpp"

#include <set>

#include "components/runtime/container_path.hpp"

namespace icosa::components::runtime {
namespace {

void read_domain_id(const sim::config::YamlField& field, ParticipantConfig& participant) {
  participant.domain_id = field.as<int>();
  participant.domain_id_source = field.file();
  if (participant.domain_id < 0 || participant.domain_id > kMaxDomainId) {
    field.fail("domain id " + std::to_string(participant.domain_id) + " is out of range: use 0-" +
               std::to_string(kMaxDomainId));
  }
}

SecurityConfig read_security(const sim::config::YamlField& field) {
  field.expect_keys({"dir", "identity"});
  const auto dir = field.child("dir");
  const auto identity = field.child("identity");
  if (!dir.defined() || !identity.defined()) {
    field.fail("security needs 'dir:' (from `icosa security init`) and 'identity:'");
  }
  return SecurityConfig{resolve_container_path(dir).string(), identity.as<std::string>(),
                        field.file()};
}

ClockSource read_clock(const sim::config::YamlField& field) {
  const auto value = field.as<std::string>();
  if (value == "wall") return ClockSource::wall;
  if (value == "sim") return ClockSource::sim;
  field.fail("unknown clock '" + value + "' (expected wall or sim)");
}

std::vector<PluginEntry> read_plugins(const sim::config::YamlField& list) {
  list.expect_sequence();
  std::vector<PluginEntry> plugins;
  std::set<std::filesystem::path> seen;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const sim::config::YamlField item = list.item(i);
    std::filesystem::path library = item.as<std::string>();
    if (library.empty()) item.fail("empty plugin path");
    // A bare name ("libx.so") is searched like dlopen does; a path follows the file rule.
    if (library.has_parent_path()) library = resolve_container_path(item);
    if (!seen.insert(library.lexically_normal()).second) {
      item.fail("plugin " + library.string() + " is listed twice");
    }
    plugins.push_back(PluginEntry{library, item});
  }
  return plugins;
}

std::vector<ComponentEntry> read_components(const sim::config::YamlField& list) {
  list.expect_sequence();
  std::vector<ComponentEntry> components;
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const sim::config::YamlField entry = list.item(i);
    entry.expect_keys({"type", "name", "params"});
    const sim::config::YamlField type = entry.child("type");
    if (!type.defined()) entry.fail("missing 'type:' (the component type to host)");
    ComponentEntry component{type.as<std::string>(), "", type, entry.child("params")};
    const sim::config::YamlField name = entry.child("name");
    component.name = name.defined() ? name.as<std::string>() : component.type;
    if (!names.insert(component.name).second) {
      (name.defined() ? name : type)
          .fail("duplicate component name '" + component.name + "' (give each a unique name:)");
    }
    if (component.params.defined()) component.params.expect_map();
    components.push_back(std::move(component));
  }
  return components;
}

}  // namespace

ContainerConfig load_container_config(const std::filesystem::path& file) {
  return parse_container_config(sim::config::YamlField::load_file(file));
}

ContainerConfig parse_container_config(const sim::config::YamlField& root) {
  if (!root.defined()) root.fail("the file is empty; it needs a 'components:' list");
  root.expect_keys(
      {"domain_id", "partitions", "clock", "state", "security", "plugins", "components"});

  ContainerConfig config;
  config.file = root.file();
  if (const auto field = root.child("domain_id"); field.defined()) {
    read_domain_id(field, config.participant);
  }
  if (const auto field = root.child("partitions"); field.defined()) {
    config.participant.partitions = field.as<std::vector<std::string>>();
  }
  if (const auto field = root.child("security"); field.defined()) {
    config.participant.security = read_security(field);
  }
  if (const auto field = root.child("clock"); field.defined()) config.clock = read_clock(field);
  if (const auto field = root.child("state"); field.defined()) {
    const auto value = field.as<std::string>();
    const auto state = state_source_named(value);
    if (!state) field.fail("unknown state '" + value + "' (expected estimated or ground_truth)");
    config.state = *state;
  }
  if (const auto list = root.child("plugins"); list.defined()) {
    config.plugins = read_plugins(list);
  }
  const sim::config::YamlField list = root.child("components");
  if (!list.defined()) root.fail("missing 'components:' list");
  config.components = read_components(list);
  return config;
}

}  // namespace icosa::components::runtime
