#include "sim/world/stick_slip_friction.hpp"

#include "sim/geometry/vec3_math.hpp"

namespace icosa::sim::world {

FrictionResult stick_slip_friction(const FrictionParameters& p, const FrictionAnchor& anchor,
                                   const geometry::Vec3& held_point, const geometry::Vec3& velocity,
                                   const geometry::Vec3& normal, double normal_force) {
  FrictionResult out;
  out.anchor.active = true;
  out.anchor.world = anchor.active ? anchor.world : held_point;
  // Only the tangential part of the stretch counts: the anchor slides along
  // the surface with the contact as the normal turns.
  const geometry::Vec3 stretch = tangential(held_point - out.anchor.world, normal);
  const geometry::Vec3 spring = -p.stiffness_n_m * stretch;
  const geometry::Vec3 trial = spring - p.damping_n_s_m * tangential(velocity, normal);
  const double size = norm(trial);
  const bool slips = anchor.active && anchor.slipping
                         ? size > p.dynamic_friction * normal_force
                         : norm(spring) > p.static_friction * normal_force;
  if (!slips) {
    const double limit = p.static_friction * normal_force;
    out.force = size > limit ? (limit / size) * trial : trial;
    out.anchor.world = held_point - stretch;  // back onto the tangent plane
    return out;
  }
  out.anchor.slipping = true;
  out.force = size > 0.0 ? (p.dynamic_friction * normal_force / size) * trial : geometry::Vec3{};
  // Re-anchored so that the spring alone pulls with the sliding force.
  out.anchor.world = held_point + (1.0 / p.stiffness_n_m) * out.force;
  return out;
}

}  // namespace icosa::sim::world
