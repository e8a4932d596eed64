#pragma once

#include <nlohmann/json.hpp>

#include "sim/world/robot_reading.hpp"

namespace icosa::sim::world {

// A robot reading as JSON (the `icosa sim` output format; see docs/sim.md).
nlohmann::ordered_json to_json(const RobotReading& reading);

}  // namespace icosa::sim::world
