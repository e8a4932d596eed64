#pragma once

#include <cstdint>
#include <vector>

#include "sim/config/yaml_field.hpp"

namespace icosa::sim::world {
struct WorldSpec;
}  // namespace icosa::sim::world

namespace icosa::components::world {

// The world publishes every robot whole or not at all: ground_truth carries msg::ROD_END_COUNT
// (12) rod ends and muscle_state / muscle_command msg::MUSCLE_COUNT (24) muscles, fewer than
// the world can simulate (32 nodes, 16 rods). A robot whose model has more nodes or muscles is
// a sim::config::ConfigError at `where` naming the robot (its index and robot_id), its model and
// the limit, before the world starts.
void check_models_fit_topics(const sim::world::WorldSpec& spec,
                             const std::vector<std::uint32_t>& robot_ids,
                             const sim::config::YamlField& where);

}  // namespace icosa::components::world
