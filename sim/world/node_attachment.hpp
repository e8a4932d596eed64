#pragma once

#include <vector>

#include "sim/geometry/icosahedron.hpp"
#include "sim/model/tensegrity_model.hpp"

// Internal to sim/world. Kept C++17-clean: the Simbody files include it.
namespace icosa::sim::world {

// Where a rod end sits: rod `rod`, at `station` in the rod's frame (origin at
// the rod's centre, x along the rod from node_a to node_b).
struct NodeAttachment {
  int rod = -1;
  geometry::Vec3 station;
};

// Which rod carries each node of `model`, and where; computed once when a
// world is built. Throws std::invalid_argument for a node on no rod, or a
// model over 16 rods or 32 nodes (the force evaluation's fixed arrays).
std::vector<NodeAttachment> attach_nodes(const model::TensegrityModel& model);

}  // namespace icosa::sim::world
