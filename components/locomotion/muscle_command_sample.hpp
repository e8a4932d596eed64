#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "components/runtime/clock.hpp"
#include "icosa/msg/muscle_command.h"

namespace icosa::components::locomotion {

// One robot's muscle_command as the locomotion components send it: `targets` (at most the
// message's 24; the rest stay 0) for the muscles of `mask`, stamped with `stamp` (the
// control instant's sim time), made for robots of `model` (the policy's model name).
msg::MuscleCommand muscle_command_sample(std::uint32_t robot_id, runtime::Timestamp stamp,
                                         const std::vector<double>& targets, std::uint32_t mask,
                                         const std::string& model);

}  // namespace icosa::components::locomotion
