#pragma once

// Internal to the Simbody files of sim/world (shard.cpp, robot_forces.cpp).
#include <vector>

#include "sim/model/tensegrity_model.hpp"
#include "sim/world/node_attachment.hpp"
#include "sim/world/robot_runtime.hpp"
#include "sim/world/simtk_convert.hpp"
#include "sim/world/terrain.hpp"

namespace icosa::sim::world {

// Adds to `forces` one custom force holding all the forces internal to one
// robot (its muscles, its rods touching each other) and between it and the
// terrain (its rods' ends and shafts, with stick-slip friction), plus the
// pushes of other robots and scheduled impulses from `runtime`. `bodies`:
// the robot's rods, in model order. Each evaluation reads the runtime's
// state and writes its evaluation outputs (tensions, contacts, next anchors).
void add_robot_forces(SimTK::GeneralForceSubsystem& forces,
                      const SimTK::SimbodyMatterSubsystem& matter,
                      const model::TensegrityModel& model,
                      std::vector<SimTK::MobilizedBodyIndex> bodies,
                      std::vector<NodeAttachment> nodes, const Terrain& terrain,
                      RobotRuntime& runtime);

}  // namespace icosa::sim::world
