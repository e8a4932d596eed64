#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "components/runtime/participant.hpp"
#include "components/runtime/state_source.hpp"
#include "sim/config/yaml_field.hpp"

namespace icosa::components::runtime {

enum class ClockSource { wall, sim };

struct ComponentEntry {
  std::string type;
  std::string name;
  sim::config::YamlField type_field;  // where the type was written, for errors
  sim::config::YamlField params;      // the entry's `params:` mapping (may be undefined)
};

struct PluginEntry {
  std::filesystem::path library;  // relative paths resolved against the file's folder
  sim::config::YamlField field;   // where it was written, for errors
};

// A container file:
//   domain_id: 0            # optional; ICOSA_DOMAIN_ID overrides
//   partitions: [fleet_a]   # optional; ICOSA_PARTITIONS overrides
//   clock: wall             # wall | sim (timers follow the clock topic)
//   state: estimated        # estimated | ground_truth: what state estimators publish on
//                           # robot_state (runtime::StateSource; icosa run --state overrides)
//   plugins: [lib/libmy_components.so]  # optional; shared libraries adding component types
//   security: {dir: secure, identity: robot}  # optional; DDS Security (icosa security init)
//   components:
//     - type: demo_robot    # a registered component type
//       name: robots        # unique; defaults to the type
//       params: {...}       # the component's parameters
struct ContainerConfig {
  std::string file;
  ParticipantConfig participant;
  ClockSource clock = ClockSource::wall;
  StateSource state = StateSource::estimated;
  std::vector<PluginEntry> plugins;
  std::vector<ComponentEntry> components;
};

// Parses and checks a container file (structure, unique names, domain id);
// the parameters themselves are checked by each component's configure().
// Every problem is a sim::config::ConfigError naming file, line and field.
ContainerConfig load_container_config(const std::filesystem::path& file);
ContainerConfig parse_container_config(const sim::config::YamlField& root);

}  // namespace icosa::components::runtime
