#pragma once

#include "sim/geometry/icosahedron.hpp"

// Kept C++17-clean: the Simbody files include it (through world_state.hpp).
namespace icosa::sim::world {

// Coulomb friction with a true static regime: a contact that touches down is
// anchored where it landed, and a tangential spring-damper ties it to that
// anchor. A sticking contact holds still under any load until its spring
// alone pulls with more than mu_s Fn (the damper's part is capped at that
// limit but cannot break the contact, so a touchdown, while Fn is still
// small, does not start a slide); then it slips. A slipping contact pulls with
// mu_d Fn along the spring-damper's direction, and its anchor is dragged along
// so that the spring alone carries mu_d Fn; it sticks again once the
// spring-damper's pull falls to mu_d Fn (it has stopped, or turned back).
// Both hold whatever the step size: nothing depends on dt.
struct FrictionParameters {
  double static_friction = 1.0;
  double dynamic_friction = 0.8;
  double stiffness_n_m = 1e5;    // of the anchor spring, tangential
  double damping_n_s_m = 600.0;  // of the anchor damper, tangential
};

// Where a contact is anchored: a point fixed in the world, and which point of
// the body it holds (that body point's position now is `held_point`).
struct FrictionAnchor {
  bool active = false;
  bool slipping = false;
  geometry::Vec3 world;
};

struct FrictionResult {
  geometry::Vec3 force;   // on the body, tangential
  FrictionAnchor anchor;  // the anchor for the next step (and whether it slips)
};

// `held_point`: the body point the anchor holds, now; `velocity`: its
// velocity; `normal`: the unit contact normal out of the other surface;
// `normal_force` >= 0. An inactive anchor is placed at `held_point` first.
FrictionResult stick_slip_friction(const FrictionParameters& p, const FrictionAnchor& anchor,
                                   const geometry::Vec3& held_point, const geometry::Vec3& velocity,
                                   const geometry::Vec3& normal, double normal_force);

}  // namespace icosa::sim::world
