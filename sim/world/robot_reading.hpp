#pragma once

#include <array>
#include <vector>

#include "sim/geometry/icosahedron.hpp"

namespace icosa::sim::world {

struct MuscleReading {
  double rest_length_m = 0.0;
  double length_m = 0.0;
  double tension_n = 0.0;
  double motor_power_w = 0.0;  // tension times reel speed (positive when reeling in)
};

// What a robot's sensors and the simulator's bookkeeping say at one instant.
struct RobotReading {
  double time_s = 0.0;
  geometry::Vec3 centre_of_mass_m;
  geometry::Vec3 velocity_m_s;  // of the centre of mass
  // The robot as a whole: the best rigid fit of its nodes to the model frame
  // (unit quaternion w, x, y, z; see body_orientation.hpp), and the angular
  // velocity that carries its angular momentum about the centre of mass with
  // its current composite inertia (L = I w).
  std::array<double, 4> orientation{1.0, 0.0, 0.0, 0.0};
  geometry::Vec3 angular_velocity_rad_s;
  std::vector<geometry::Vec3> nodes_m;
  std::vector<bool> node_in_contact;
  std::vector<double> node_contact_force_n;
  std::vector<bool> node_slipping;  // in contact and sliding (friction at its dynamic limit)
  // In contact, and the contact is with an obstacle (not the ground).
  std::vector<bool> node_on_obstacle;
  int shaft_contacts = 0;     // rods touching the ground between their ends
  int rod_contacts = 0;       // pairs of this robot's rods touching each other
  int robot_contacts = 0;     // pairs of a rod of this robot and one of another touching
  int obstacle_contacts = 0;  // rod ends and shafts touching an obstacle
  int base_face = -1;  // index into the model's hull_faces; -1 unless exactly 3 contacts form one
  std::vector<MuscleReading> muscles;
  double kinetic_energy_j = 0.0;
  double elastic_energy_j = 0.0;  // cables + contact and friction springs (not robot-robot)
  double gravity_energy_j = 0.0;  // m g z, zero at z = 0
  bool infeasible = false;        // a muscle over its limit while fully let out
};

}  // namespace icosa::sim::world
