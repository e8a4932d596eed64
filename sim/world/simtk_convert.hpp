#pragma once

// Internal to the Simbody files of sim/world (shard.cpp, robot_forces.cpp):
// it includes <Simbody.h>, about 5 s of compile time per file.
#include <Simbody.h>

#include "sim/geometry/icosahedron.hpp"

namespace icosa::sim::world {

inline SimTK::Vec3 to_simtk(const geometry::Vec3& v) { return {v.x, v.y, v.z}; }
inline geometry::Vec3 from_simtk(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }

}  // namespace icosa::sim::world
