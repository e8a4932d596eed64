#include "sim/model/tensegrity_model.hpp"

#include <algorithm>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "sim/config/config_directory.hpp"
#include "sim/model/model_origins.hpp"

namespace icosa::sim::model {
namespace {

using config::YamlField;
using detail::read_number;
using detail::record_origin;

// The child `key` of `parent`, or a ConfigError at the parent when it is missing.
YamlField require(const YamlField& parent, const std::string& key, const std::string& hint) {
  YamlField child = parent.child(key);
  if (!child.defined()) {
    YamlField(parent.node(), parent.file(), child.path())
        .fail("missing required field (" + hint + ")");
  }
  return child;
}

// `nodes: [a, b]` of a rod or muscle entry.
std::pair<int, int> read_node_pair(TensegrityModel& model, const std::string& model_key,
                                   const YamlField& entry) {
  const YamlField field = require(entry, "nodes", "the two node indices, e.g. [0, 6]");
  const auto pair = field.as<std::vector<int>>();
  if (pair.size() != 2) {
    field.fail("expected two node indices [a, b], got " + std::to_string(pair.size()));
  }
  detail::record_origin(model, model_key + ".nodes", field);
  return {pair[0], pair[1]};
}

std::string read_name(const YamlField& entry, const std::string& fallback) {
  const YamlField field = entry.child("name");
  return field.defined() ? field.as<std::string>() : fallback;
}

// A per-entry value, else the defaults' value, else the struct default.
void read_with_default(TensegrityModel& model, const std::string& model_key, const YamlField& entry,
                       const YamlField& defaults, const std::string& key, double& value) {
  if (!detail::read_number(model, model_key, entry, key, value)) {
    detail::read_number(model, model_key, defaults, key, value);
  }
}

void read_nodes(TensegrityModel& model, const YamlField& root) {
  const YamlField nodes = require(root, "nodes", "a list of [x, y, z] positions in metres");
  nodes.expect_sequence();
  detail::record_origin(model, "nodes", nodes);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const YamlField item = nodes.item(i);
    const auto xyz = item.as<std::vector<double>>();
    if (xyz.size() != 3) {
      item.fail("expected a position [x, y, z], got " + std::to_string(xyz.size()) + " numbers");
    }
    detail::record_origin(model, item.path(), item);
    model.nodes.push_back(geometry::Vec3{xyz[0], xyz[1], xyz[2]});
  }
}

// How rods: and muscles: read one entry (already checked for its keys, its origin recorded).
using ReadMember = void (*)(TensegrityModel& model, const YamlField& entry, const std::string& key,
                            std::size_t index, const YamlField& defaults);

// What rods: and muscles: share: root's `defaults_key` (keys checked against default_keys),
// then its list `list_key` of {name, nodes: [a, b], ...} entries, each checked against
// entry_keys and its origin recorded before `read` reads it.
void read_members(TensegrityModel& model, const YamlField& root, const std::string& list_key,
                  const std::string& defaults_key,
                  const std::vector<std::string_view>& default_keys,
                  const std::vector<std::string_view>& entry_keys, ReadMember read) {
  const YamlField defaults = root.child(defaults_key);
  if (defaults.defined()) defaults.expect_keys(default_keys);
  const YamlField list = require(root, list_key, "a list of {name, nodes: [a, b]}");
  list.expect_sequence();
  detail::record_origin(model, list_key, list);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YamlField entry = list.item(i);
    entry.expect_keys(entry_keys);
    const std::string key = entry.path();
    detail::record_origin(model, key, entry);
    read(model, entry, key, i, defaults);
  }
}

void read_rod(TensegrityModel& model, const YamlField& entry, const std::string& key,
              std::size_t index, const YamlField& defaults) {
  RodSpec rod;
  rod.name = read_name(entry, "rod" + std::to_string(index));
  std::tie(rod.node_a, rod.node_b) = read_node_pair(model, key, entry);
  read_with_default(model, key + ".mass_kg", entry, defaults, "mass_kg", rod.mass_kg);
  read_with_default(model, key + ".radius_m", entry, defaults, "radius_m", rod.radius_m);
  read_with_default(model, key + ".tube_mass_fraction", entry, defaults, "tube_mass_fraction",
                    rod.tube_mass_fraction);
  model.rods.push_back(rod);
}

void read_muscle(TensegrityModel& model, const YamlField& entry, const std::string& key,
                 std::size_t index, const YamlField& defaults) {
  MuscleSpec muscle;
  muscle.name = read_name(entry, "m" + std::to_string(index));
  std::tie(muscle.node_a, muscle.node_b) = read_node_pair(model, key, entry);
  read_with_default(model, key + ".stiffness_n_m", entry, defaults, "stiffness_n_m",
                    muscle.stiffness_n_m);
  read_with_default(model, key + ".damping_n_s_m", entry, defaults, "damping_n_s_m",
                    muscle.damping_n_s_m);
  read_with_default(model, key + ".rest_length_m", entry, defaults, "rest_length_m",
                    muscle.rest_length_m);
  if (const YamlField enabled = entry.child("enabled"); enabled.defined()) {
    muscle.enabled = enabled.as<bool>();
  }
  model.muscles.push_back(muscle);
}

void read_rods(TensegrityModel& model, const YamlField& root) {
  read_members(model, root, "rods", "rod_defaults", {"mass_kg", "radius_m", "tube_mass_fraction"},
               {"name", "nodes", "mass_kg", "radius_m", "tube_mass_fraction"}, read_rod);
}

void read_muscles(TensegrityModel& model, const YamlField& root) {
  read_members(model, root, "muscles", "muscle_defaults",
               {"stiffness_n_m", "damping_n_s_m", "rest_length_m"},
               {"name", "nodes", "stiffness_n_m", "damping_n_s_m", "rest_length_m", "enabled"},
               read_muscle);
}

TensegrityModel parse_model(const YamlField& root) {
  root.expect_keys({"name", "topology", "nodes", "rod_defaults", "rods", "muscle_defaults",
                    "muscles", "motor", "contact"});
  TensegrityModel model;
  model.source_file = root.file();
  const YamlField name = require(root, "name", "the robot's name, e.g. superball");
  model.name = name.as<std::string>();
  detail::record_origin(model, "name", name);
  if (const YamlField topology = root.child("topology"); topology.defined()) {
    model.topology = topology.as<std::string>();
    detail::record_origin(model, "topology", topology);
  } else {
    model.topology = "generic";
  }
  read_nodes(model, root);
  read_rods(model, root);
  read_muscles(model, root);
  if (const YamlField motor = root.child("motor"); motor.defined()) {
    detail::read_motor(model, motor);
  }
  if (const YamlField contact = root.child("contact"); contact.defined()) {
    detail::read_contact(model, contact);
  }
  validate(model);
  model.hull_faces = compute_hull_faces(model);
  return model;
}

}  // namespace

TensegrityModel load_model(const std::filesystem::path& file) {
  return parse_model(YamlField::load_file(file));
}

TensegrityModel load_model_from_string(const std::string& text, const std::string& file_label) {
  return parse_model(YamlField::load_string(text, file_label));
}

std::filesystem::path robots_directory() { return config::config_directory() / "robots"; }

TensegrityModel load_model_preset(const std::string& name) {
  const std::filesystem::path directory = robots_directory();
  const bool plain = !name.empty() && name.find_first_of("/\\") == std::string::npos &&
                     name != "." && name != "..";
  const std::filesystem::path file = directory / (name + ".yaml");
  std::error_code error;
  if (!plain || !std::filesystem::is_regular_file(file, error)) {
    std::vector<std::string> available;
    for (const auto& entry : std::filesystem::directory_iterator(directory, error)) {
      if (entry.path().extension() == ".yaml") available.push_back(entry.path().stem().string());
    }
    std::sort(available.begin(), available.end());
    std::string listing;
    for (const auto& preset : available) listing += (listing.empty() ? "" : ", ") + preset;
    throw config::ConfigError("unknown robot preset '" + name + "': no file " + file.string() +
                              " (available: " + (listing.empty() ? "none" : listing) +
                              "; set ICOSA_CONFIG_DIR to use another config directory)");
  }
  return load_model(file);
}

}  // namespace icosa::sim::model
