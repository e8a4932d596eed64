#pragma once

#include <cmath>

#include "sim/model/tensegrity_model.hpp"
#include "sim/world/placement.hpp"
#include "sim/world/world.hpp"

namespace icosa::sim::world::testing {

// The superball preset, with zero muscle damping unless asked otherwise.
inline model::TensegrityModel superball(double damping = 0.0) {
  model::TensegrityModel model = model::load_model_preset("superball");
  for (auto& muscle : model.muscles) muscle.damping_n_s_m = damping;
  return model;
}

// The superball preset as shipped (its own muscle damping).
inline model::TensegrityModel superball_preset() { return model::load_model_preset("superball"); }

// One free rod of the superball's dimensions (1.5 m, 3 kg, its end caps), no
// muscles: for contact and friction tests.
inline model::TensegrityModel single_rod() {
  const model::TensegrityModel preset = superball_preset();
  model::TensegrityModel model;
  model.name = "single-rod";
  model.nodes = {geometry::Vec3{-0.75, 0.0, 0.0}, geometry::Vec3{0.75, 0.0, 0.0}};
  model::RodSpec rod = preset.rods[0];
  rod.node_a = 0;
  rod.node_b = 1;
  model.rods = {rod};
  model.motor = preset.motor;
  model.contact = preset.contact;
  return model;
}

// The quaternion product a b (w, x, y, z): turn by b, then by a.
inline std::array<double, 4> compose(const std::array<double, 4>& a,
                                     const std::array<double, 4>& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

using world::first_equilateral_face;

// One robot with its first equilateral face down, centre at height `z`.
inline world::WorldSpec single_robot_world(model::TensegrityModel model, double z = 1.0,
                                           bool gravity = true) {
  world::WorldSpec spec;
  spec.gravity = gravity;
  const auto orientation = face_down_orientation(model, first_equilateral_face(model));
  spec.robots.push_back(
      world::RobotPlacement{std::move(model), geometry::Vec3{0.0, 0.0, z}, orientation});
  return spec;
}

inline double total_energy(const world::RobotReading& r) {
  return r.kinetic_energy_j + r.elastic_energy_j + r.gravity_energy_j;
}

inline int contact_count(const world::RobotReading& r) {
  int count = 0;
  for (const bool c : r.node_in_contact) count += c ? 1 : 0;
  return count;
}

// A unit quaternion (w, x, y, z) turning `angle` about unit axis (x, y, z).
inline std::array<double, 4> axis_angle(double x, double y, double z, double angle) {
  const double s = std::sin(angle / 2.0);
  return {std::cos(angle / 2.0), x * s, y * s, z * s};
}

}  // namespace icosa::sim::world::testing
