#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "icosa/msg/all_types.h"

namespace icosa::sim::world {
struct WorldSpec;
}

namespace icosa::components::world {

// The world_map sample of a world: its base terrain sampled on a grid that covers the robots'
// start positions and the obstacles with a margin, the obstacles, and each robot's rods and
// cables (robot_ids[i] is spec.robots[i]), keyed by `world` (who publishes it). No Simbody: it
// reads the spec only.
msg::WorldMap world_map_sample(const std::string& world, const sim::world::WorldSpec& spec,
                               const std::vector<std::uint32_t>& robot_ids);

}  // namespace icosa::components::world
