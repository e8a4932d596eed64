#pragma once

#include "sim/model/tensegrity_model.hpp"
#include "sim/world/robot_reading.hpp"
#include "sim/world/robot_runtime.hpp"

// Internal to sim/world.
namespace icosa::sim::world {

// The rest of a reading whose motion (nodes_m among it) is filled: contacts,
// muscles, elastic energy, orientation, base face and the infeasible flag,
// from the robot's state and its last force evaluation.
void read_contacts_and_muscles(const model::TensegrityModel& model, const RobotRuntime& runtime,
                               RobotReading& out);

}  // namespace icosa::sim::world
