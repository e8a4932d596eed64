#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "sim/model/tensegrity_model.hpp"
#include "sim/world/terrain.hpp"

namespace icosa::sim::world {

// Where a robot starts: its model frame moved to `position_m` and turned by
// the unit quaternion `orientation` (w, x, y, z).
struct RobotPlacement {
  model::TensegrityModel model;
  geometry::Vec3 position_m{0.0, 0.0, 1.0};
  std::array<double, 4> orientation{1.0, 0.0, 0.0, 0.0};
};

// Everything fixed about a world; its mutable state lives in World.
struct WorldSpec {
  std::vector<RobotPlacement> robots;
  std::shared_ptr<const Terrain> terrain = std::make_shared<FlatTerrain>();
  bool gravity = true;
  double gravity_m_s2 = 9.81;
  double step_s = 0.001;
  // Actuation noise x% (5.3.5), 0-300: a motor's speed z becomes z (1 + u x/100)
  // with u uniform in [-1, 1], drawn per muscle once per control period (each
  // set_targets of that muscle) and held, not redrawn every step (which would
  // average it away). Above 100% a motor may run away from its target.
  double actuation_noise_percent = 0.0;
  // Motor speed factor (1: the model's speed).
  double motor_speed_factor = 1.0;
  std::uint64_t seed = 1;
  // Robot r draws its noise from stream noise_stream_offset + r of the seed, so that a
  // learner that splits one batch of episodes over processes (MPI ranks) gives each
  // episode the noise it would get in the whole batch.
  std::size_t noise_stream_offset = 0;
  // Threads stepping the world (0: all cores). Robots are split into that many
  // Simbody systems stepped in parallel; robot-robot contact is found between
  // steps from all of them, so the results do not depend on the count.
  unsigned threads = 1;
  // Whether robots collide with each other. Off only for worlds that batch independent
  // episodes (a learner's evaluations): each robot then moves exactly as it would alone.
  bool robots_collide = true;
};

// A scheduled push on one robot: `impulse_n_s` spread over one step at time_s,
// applied at the robot's rods' centres in proportion to their mass.
struct ScheduledImpulse {
  std::size_t robot = 0;
  double time_s = 0.0;
  geometry::Vec3 impulse_n_s;
};

}  // namespace icosa::sim::world
