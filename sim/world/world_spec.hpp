#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "sim/model/tensegrity_model.hpp"
#include "sim/world/terrain.hpp"

namespace icosa::sim {

// Where a robot starts: its model frame moved to `position_m` and turned by
// the unit quaternion `orientation` (w, x, y, z).
struct RobotPlacement {
  TensegrityModel model;
  Vec3 position_m{0.0, 0.0, 1.0};
  std::array<double, 4> orientation{1.0, 0.0, 0.0, 0.0};
};

// Everything fixed about a world; its mutable state lives in World.
struct WorldSpec {
  std::vector<RobotPlacement> robots;
  std::shared_ptr<const Terrain> terrain = std::make_shared<FlatTerrain>();
  bool gravity = true;
  double gravity_m_s2 = 9.81;
  double step_s = 0.001;
  // Actuation noise x%: each step's rest-length change is z +- z*x/100 (5.3.5).
  double actuation_noise_percent = 0.0;
  // Motor speed factor (1: the model's speed).
  double motor_speed_factor = 1.0;
  std::uint64_t seed = 1;
  // Threads stepping the world (0: all cores). Robots never interact, so
  // they are split into that many independent Simbody systems; the results
  // do not depend on the count.
  unsigned threads = 1;
};

// A scheduled push on one robot: `impulse_n_s` spread over one step at time_s,
// applied at the robot's rods' centres in proportion to their mass.
struct ScheduledImpulse {
  std::size_t robot = 0;
  double time_s = 0.0;
  Vec3 impulse_n_s;
};

}  // namespace icosa::sim
