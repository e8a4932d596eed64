#pragma once

#include <cstdint>

#include "icosa/msg/all_types.h"
#include "sim/world/robot_reading.hpp"

namespace icosa::components::world {

// A robot's reading as the world's ground_truth sample (and its muscles as muscle_state).
msg::GroundTruth ground_truth_sample(const sim::world::RobotReading& reading,
                                     std::uint32_t robot_id, const msg::Time& stamp);
msg::MuscleState muscle_state_sample(const sim::world::RobotReading& reading,
                                     std::uint32_t robot_id, const msg::Time& stamp);

}  // namespace icosa::components::world
