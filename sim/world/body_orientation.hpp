#pragma once

#include <array>
#include <vector>

#include "sim/geometry/icosahedron.hpp"

namespace icosa::sim::world {

// The rotation that best maps a robot's nodes in its model frame onto where they
// are now (least squares over all nodes, after removing both centroids; Horn's
// closed form with unit quaternions). A tensegrity has no rigid body frame: this
// is the orientation of the robot as a whole, exact for an undeformed robot and
// the best rigid fit of a deformed one. Returns a unit quaternion (w, x, y, z)
// with w >= 0; identity when fewer than three nodes are given.
std::array<double, 4> best_fit_orientation(const std::vector<geometry::Vec3>& model_nodes,
                                           const std::vector<geometry::Vec3>& world_nodes);

}  // namespace icosa::sim::world
