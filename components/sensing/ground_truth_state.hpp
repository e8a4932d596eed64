#pragma once

#include "icosa/msg/all_types.h"

namespace icosa::components::sensing {

// The robot_state of a perfect estimator: ground truth as a controller would read it (a
// mission's `state: ground_truth`): the pose, velocity, contacts and base face of the truth,
// zero covariances, leaning when a rod end touches an obstacle or another robot's rod (what
// flop and roll's headless runs use), source 1.
msg::RobotState state_from_ground_truth(const msg::GroundTruth& truth);

}  // namespace icosa::components::sensing
