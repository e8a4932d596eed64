#pragma once

#include <cstdint>
#include <string>

#include "components/sensing/estimation/robot_estimate.hpp"
#include "icosa/msg/all_types.h"

namespace icosa::components::sensing {

// An estimate as the robot_state controllers read (source 0: estimated).
msg::RobotState state_message(std::uint32_t robot_id, const estimation::RobotEstimate& estimate);

// Whether end cap `health` counts as degraded: a sensor not ok, or more than
// kMissingDegraded of its samples missing.
inline constexpr double kMissingDegraded = 0.05;
bool degraded(const estimation::EndCapHealth& health);
// "end cap 3: imu dead; end cap 7: 12 % of samples missing" (empty when all are fine).
std::string describe_health(const estimation::RobotEstimate& estimate);

}  // namespace icosa::components::sensing
