#pragma once

#include <vector>

#include "sim/world/world_state.hpp"

// Internal to sim/world. Kept C++17-clean: the Simbody files include it.
namespace icosa::sim::world {

// What the world keeps per robot beside its rods' Simbody state: the robot's
// part of the WorldState (its `rods` left empty: the shard's Simbody state
// holds them), this step's push from scheduled impulses, and what every force
// evaluation writes (derived from the state, for readings and the next step).
struct RobotRuntime {
  RobotState state;
  geometry::Vec3 external_force_n;  // this step's scheduled impulses, spread over the step
  // Written by every force evaluation:
  mutable std::vector<double> tensions_n;
  mutable std::vector<double> lengths_m;
  mutable std::vector<double> contact_force_n;  // per contact slot
  mutable std::vector<double> penetration_m;    // per slot
  mutable std::vector<bool> slipping;           // per slot
  mutable std::vector<bool> on_obstacle;        // per slot: the contact is an obstacle's
  mutable std::vector<FrictionAnchor> next_anchors;
  mutable std::vector<geometry::Vec3> next_anchor_stations_m;
  mutable int rod_contacts = 0;           // pairs of this robot's rods touching
  mutable double contact_energy_j = 0.0;  // normal and friction springs, rod-rod springs

  // Sizes the evaluation outputs for `muscles` muscles and `slots` contact slots.
  void size_outputs(std::size_t muscles, std::size_t slots) {
    tensions_n.assign(muscles, 0.0);
    lengths_m.assign(muscles, 0.0);
    contact_force_n.assign(slots, 0.0);
    penetration_m.assign(slots, 0.0);
    slipping.assign(slots, false);
    on_obstacle.assign(slots, false);
    next_anchors.assign(slots, FrictionAnchor{});
    next_anchor_stations_m.assign(slots, geometry::Vec3{});
  }

  // The anchors found by the step's force evaluation hold from now on.
  void commit_anchors() {
    state.friction_anchors = next_anchors;
    state.anchor_stations_m = next_anchor_stations_m;
  }
};

}  // namespace icosa::sim::world
