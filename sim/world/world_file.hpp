#pragma once

#include <filesystem>

#include "sim/config/yaml_field.hpp"
#include "sim/world/world_spec.hpp"

namespace icosa::sim::world {

// Reads a world from YAML:
//   step_s: 0.001
//   gravity: true
//   seed: 1
//   actuation_noise_percent: 0      # 0-300 (5.3.5 goes up to 300 %)
//   motor_speed_factor: 1
//   threads: 1                       # 0: all cores (robots split into independent systems)
//   terrain: {type: flat}            # the default
//   # or {type: incline, angle_deg: 5}  (rising toward +x, |angle| < 60)
//   # or {type: hills, max_grade_deg: 10, seed: 3, extent_m: 20, hill_radius_m: 3}
//   #   random hills and hollows whose steepest slope is max_grade_deg
//   #   (required, 0-60), inside the square |x|, |y| <= extent_m/2 (z = 0
//   #   outside); seed (default 1), extent_m (20), hill_radius_m (3: the
//   #   mean radius of one hill; extent_m 2.5-100 times it)
//   obstacles:                       # static, standing on the terrain
//     - box: {centre_m: [x, y], size_m: [sx, sy, sz], yaw_deg: 0}
//     - cylinder: {centre_m: [x, y], radius_m: 0.5, height_m: 0.3}
//   #   top at sz / height_m above the ground under the centre; see
//   #   CompositeTerrain for how contact sees them
//   robots:
//     - model: superball             # a preset name, or a path to a model file
//       position_m: [0, 0, 1]
//       yaw_deg: 0                   # turn about z
//       model_overrides: {...}       # see apply_overrides()
//   sensors: {...}                   # the sensor models: sim/sensors/sensor_file.hpp
//   #   (read there, not here: sim/sensors builds on sim/world)
// Every problem is a config::ConfigError naming file, line and field.
WorldSpec load_world(const std::filesystem::path& file);
WorldSpec parse_world(const config::YamlField& root);

// The static obstacles of a world (those of its terrain's `obstacles:`; none without).
std::vector<Obstacle> world_obstacles(const WorldSpec& spec);

// A preset name ("superball") or a path to a model file.
model::TensegrityModel load_model_by_name(const std::string& name_or_path);

// A world file's terrain map ({type: flat} | {type: incline, angle_deg} |
// {type: hills, max_grade_deg, seed, extent_m, hill_radius_m}); mistakes name their field.
std::shared_ptr<const Terrain> parse_terrain(const config::YamlField& terrain);

}  // namespace icosa::sim::world
