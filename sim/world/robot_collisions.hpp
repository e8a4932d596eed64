#pragma once

#include <vector>

#include "sim/geometry/icosahedron.hpp"
#include "sim/world/robot_runtime.hpp"
#include "sim/world/world_spec.hpp"

// Internal to sim/world. Kept C++17-clean: the Simbody files include it.
namespace icosa::sim::world {

// Where a rod is and how it moves, in plain vectors: what robot-robot
// contact needs of every rod at the start of a step.
struct RodKinematics {
  geometry::Vec3 a, b;  // the rod's ends (its axis)
  geometry::Vec3 centre;
  geometry::Vec3 velocity;          // of the centre
  geometry::Vec3 angular_velocity;  // Ground frame
  double half_length = 0.0;
  double radius = 0.0;
};

// Robot against robot: every rod pair of two robots whose bounding spheres
// meet, from `kinematics` (per robot, per rod: the state at the start of the
// step), in a fixed order, so the result does not depend on how robots are
// split over threads. Sets each robot's robot_pushes and robot_contacts.
// Normal force only, with the two models' mean stiffness and dissipation.
void collide_robots(const WorldSpec& spec,
                    const std::vector<std::vector<RodKinematics>>& kinematics,
                    std::vector<RobotRuntime>& runtimes);

}  // namespace icosa::sim::world
