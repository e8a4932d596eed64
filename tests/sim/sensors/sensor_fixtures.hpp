#pragma once

#include <array>

#include "sim/geometry/vec3_math.hpp"
#include "sim/sensors/robot_sensors.hpp"
#include "sim/world/world.hpp"
#include "tests/sim/world/world_fixtures.hpp"

namespace icosa::sim::sensors::testing {

// One superball, its first equilateral face down, centre at `z` (muscle damping 300 N s/m
// settles it in a few seconds: tests/sim/world/test_world.cpp).
inline world::WorldSpec one_superball(double z = 0.7, bool gravity = true) {
  return world::testing::single_robot_world(world::testing::superball(300.0), z, gravity);
}

// The unit vector along end cap `node`'s rod, from its other end toward it, in Ground.
inline geometry::Vec3 outward(const model::TensegrityModel& model,
                              const world::RobotReading& reading, int node) {
  for (const model::RodSpec& rod : model.rods) {
    if (rod.node_a != node && rod.node_b != node) continue;
    const int other = rod.node_a == node ? rod.node_b : rod.node_a;
    const geometry::Vec3 d = reading.nodes_m[node] - reading.nodes_m[other];
    return (1.0 / geometry::norm(d)) * d;
  }
  return {};
}

}  // namespace icosa::sim::sensors::testing
