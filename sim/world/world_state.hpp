#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "sim/geometry/icosahedron.hpp"
#include "sim/world/stick_slip_friction.hpp"
#include "sim/world/world_spec.hpp"

// Kept C++17-clean (the Simbody files include it); the comparisons are
// defined in world_state.cpp.
namespace icosa::sim::world {

// One rod (a free rigid body) at one instant.
struct RodState {
  std::array<double, 4> orientation{1.0, 0.0, 0.0, 0.0};  // rod frame in Ground (w, x, y, z)
  geometry::Vec3 position_m;                              // of the rod's centre
  geometry::Vec3 angular_velocity_rad_s;                  // in Ground
  geometry::Vec3 velocity_m_s;                            // of the centre
  bool operator==(const RodState& other) const;
};

// A push on one rod: a torque about its centre and a force, in Ground.
struct RodPush {
  geometry::Vec3 torque_n_m;
  geometry::Vec3 force_n;
  bool operator==(const RodPush& other) const;
};

// Everything about one robot that a step changes. Contact slots: one per
// rod end (node n: slot n), then one per rod shaft (rod k: slot nodes + k).
struct RobotState {
  std::vector<RodState> rods;
  // Motors, per muscle.
  std::vector<double> rest_lengths_m;
  std::vector<double> targets_m;
  std::vector<bool> muscle_enabled;
  std::vector<double> reel_speed_m_s;  // last step's rest-length change rate
  std::vector<double> motor_noise;     // the motor runs at (1 + noise) times its speed
  bool infeasible = false;             // a muscle over its limit while fully let out
  // Friction anchors in force, per contact slot, and the material point of
  // its rod (in the rod's frame) each holds.
  std::vector<FrictionAnchor> friction_anchors;
  std::vector<geometry::Vec3> anchor_stations_m;
  // Pushes from other robots' rods, per rod, found at the start of the last
  // step, and how many rod pairs made them.
  std::vector<RodPush> robot_pushes;
  int robot_contacts = 0;
  // Draws the actuation noise (one stream per robot).
  std::mt19937_64 noise_generator;
  bool operator==(const RobotState& other) const;
};

// The whole mutable state of a World (the WorldSpec is its immutable model,
// as MuJoCo's mjData is to mjModel). A plain value: copy it, compare it,
// restore it into any World built from the same spec (World::restore_state),
// whatever its thread count.
struct WorldState {
  std::uint64_t step_count = 0;
  double time_s = 0.0;  // step_count * the spec's step_s
  std::vector<RobotState> robots;
  std::vector<ScheduledImpulse> impulses;  // every impulse scheduled, past ones too
  bool operator==(const WorldState& other) const;
};

// Throws std::invalid_argument, naming what does not fit, unless `state` has
// the shape of a state of a world built from `spec` (robot, rod, muscle and
// contact-slot counts, the step count's time, impulses for existing robots).
void check_state_fits(const WorldState& state, const WorldSpec& spec);

}  // namespace icosa::sim::world
