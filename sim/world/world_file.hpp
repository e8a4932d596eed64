#pragma once

#include <filesystem>

#include "sim/config/yaml_field.hpp"
#include "sim/world/world_spec.hpp"

namespace icosa::sim {

// Reads a world from YAML:
//   step_s: 0.001
//   gravity: true
//   seed: 1
//   actuation_noise_percent: 0
//   motor_speed_factor: 1
//   terrain: {type: flat}            # or {type: incline, angle_deg: 5}
//   robots:
//     - model: superball             # a preset name, or a path to a model file
//       position_m: [0, 0, 1]
//       yaw_deg: 0                   # turn about z
//       model_overrides: {...}       # see apply_overrides()
// Every problem is a config::ConfigError naming file, line and field.
WorldSpec load_world(const std::filesystem::path& file);
WorldSpec parse_world(const config::YamlField& root);

// A preset name ("superball") or a path to a model file.
TensegrityModel load_model_by_name(const std::string& name_or_path);

}  // namespace icosa::sim
