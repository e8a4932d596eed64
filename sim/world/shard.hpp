#pragma once

#include <memory>
#include <vector>

#include "sim/world/robot_collisions.hpp"
#include "sim/world/robot_reading.hpp"
#include "sim/world/robot_runtime.hpp"
#include "sim/world/world_spec.hpp"
#include "sim/world/world_state.hpp"

// Internal to sim/world. Simbody stays in shard.cpp: this header is plain.
namespace icosa::sim::world {

// The Simbody system of a block of the world's robots (their rods, gravity,
// one RobotForces per robot). Shards step independently between the
// robot-robot contact passes, on parallel threads when WorldSpec::threads > 1.
// `spec` and `runtimes` (indexed by world robot) must outlive the shard and
// `runtimes` must not be resized: its robots' forces hold references into it.
class Shard {
 public:
  Shard(const WorldSpec& spec, std::vector<std::size_t> robots,
        std::vector<RobotRuntime>& runtimes);
  ~Shard();
  Shard(const Shard&) = delete;
  Shard& operator=(const Shard&) = delete;

  // World robot indices of the shard's robots, in slot order.
  const std::vector<std::size_t>& robots() const;

  // One semi-explicit Euler step to `next_time` (forces, then each robot's
  // anchors committed and motors moved, u += dt u', q += dt q'(u)). Throws
  // std::runtime_error when the state turns non-finite.
  void step(double next_time);

  // Where every rod of the shard's robots is now, into kinematics[robot].
  void gather_kinematics(std::vector<std::vector<RodKinematics>>& kinematics) const;

  // The shard's robots' rods into / from robots[robot].rods (world robot
  // indices); restore_rods starts from the initial Simbody state at `time_s`.
  void save_rods(std::vector<RobotState>& robots) const;
  void restore_rods(const std::vector<RobotState>& robots, double time_s);
  // The rods of the robot in `slot` alone (what save_rods writes for it).
  void read_rods(std::size_t slot, std::vector<RodState>& rods) const;

  // Evaluates the forces (refreshing the runtimes' evaluation outputs) and
  // fills the reading's motion of the robot in `slot`: centre of mass,
  // velocity, angular velocity, node positions, kinetic and gravity energy.
  void read_motion(std::size_t slot, RobotReading& out) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace icosa::sim::world
