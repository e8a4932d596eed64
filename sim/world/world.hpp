#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "sim/world/robot_reading.hpp"
#include "sim/world/world_spec.hpp"

namespace icosa::sim {

// N tensegrity robots in one Simbody system, stepped at a fixed step with
// semi-explicit Euler. The system is built once; reset() starts over from a
// fresh state, cheaply. Simbody stays inside world.cpp (its headers are slow
// to compile, and world.cpp is built as C++17: Simbody 3.7's headers do not
// compile as C++20), so this header is safe to include anywhere and must stay
// valid C++17.
//
// Each robot is 6 free rigid rods (capsules: a tube plus two end caps); its 24
// muscles, its rods touching each other and the terrain (ends and shafts,
// with stick-slip friction) are one custom force. Rods of different robots
// collide too (found between steps, see World::Impl::collide_robots). A motor
// per muscle slews its rest length toward the target at the motor speed;
// above the tension limit it is back-driven and lets cable out.
class World {
 public:
  explicit World(WorldSpec spec);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Back to time 0: initial poses, zero velocity, the models' rest lengths
  // and targets, no scheduled impulses, a reseeded noise generator.
  void reset();
  void step();
  // Steps until time_s() has advanced by `seconds` (rounded to whole steps).
  void advance(double seconds);

  double time_s() const;
  std::size_t robot_count() const;
  const WorldSpec& spec() const;

  // Motor targets: muscles whose bit is set in `mask` take targets_m[i].
  void set_targets(std::size_t robot, const std::vector<double>& targets_m,
                   std::uint32_t mask = 0xFFFFFFu);
  // Muscles that exert no force (broken) from the next step on (a read()
  // in between does not delay it).
  void disable_muscle(std::size_t robot, std::size_t muscle);
  void schedule_impulse(const ScheduledImpulse& impulse);

  RobotReading read(std::size_t robot) const;
  bool any_infeasible() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace icosa::sim
