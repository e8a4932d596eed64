#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "sim/world/robot_reading.hpp"
#include "sim/world/world_spec.hpp"
#include "sim/world/world_state.hpp"

namespace icosa::sim::world {

// N tensegrity robots in Simbody systems (shards), stepped at a fixed step with
// semi-explicit Euler. The systems are built once; reset() starts over from
// the initial state, cheaply, and save_state()/restore_state() read and write
// the whole mutable state as a plain WorldState (the WorldSpec is the
// immutable model). Simbody stays inside shard.cpp and robot_forces.cpp (its
// headers are slow to compile, and those files are built as C++17: Simbody
// 3.7's headers do not compile as C++20), so this header is safe to include
// anywhere.
//
// Each robot is 6 free rigid rods (capsules: a tube plus two end caps); its 24
// muscles, its rods touching each other and the terrain (ends and shafts,
// with stick-slip friction) are one custom force. Rods of different robots
// collide too (found between steps, see robot_collisions.hpp). A motor
// per muscle slews its rest length toward the target at the motor speed;
// above the tension limit it is back-driven and lets cable out.
class World {
 public:
  explicit World(WorldSpec spec);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Back to time 0: initial poses, zero velocity, the models' rest lengths
  // and targets, no scheduled impulses, a reseeded noise generator (that is,
  // restore_state(initial_state())).
  void reset();
  const WorldState& initial_state() const;
  // Everything a step changes, as a plain value: a world restored to it (this
  // one, or another built from the same spec, whatever its thread count)
  // continues bit for bit as this one does from here.
  WorldState save_state() const;
  // Throws std::invalid_argument, changing nothing, when `state` does not fit
  // this world (robot, rod, muscle or contact-slot counts; its time).
  void restore_state(const WorldState& state);
  void step();
  // Steps until time_s() has advanced by `seconds` (rounded to whole steps).
  void advance(double seconds);

  double time_s() const;
  std::size_t robot_count() const;
  const WorldSpec& spec() const;
  // A robot's motors now: rest lengths and targets, per muscle.
  const std::vector<double>& rest_lengths_m(std::size_t robot) const;
  const std::vector<double>& targets_m(std::size_t robot) const;

  // Motor targets: muscles whose bit is set in `mask` take targets_m[i].
  void set_targets(std::size_t robot, const std::vector<double>& targets_m,
                   std::uint32_t mask = 0xFFFFFFu);
  // Muscles that exert no force (broken) from the next step on (a read()
  // in between does not delay it).
  void disable_muscle(std::size_t robot, std::size_t muscle);
  void schedule_impulse(const ScheduledImpulse& impulse);

  RobotReading read(std::size_t robot) const;
  // A robot's rods now (what save_state() holds for it, without copying the whole state):
  // for sensor models that run every control period.
  std::vector<RodState> rods(std::size_t robot) const;
  // A muscle of the robot went over its tension limit while fully let out (it stays so).
  bool infeasible(std::size_t robot) const;
  bool any_infeasible() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace icosa::sim::world
