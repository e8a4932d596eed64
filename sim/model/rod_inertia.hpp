#pragma once

#include "sim/model/tensegrity_model.hpp"

namespace icosa::sim::model {

// The mass properties of one rod about its centre, in its own frame (the axis
// joins its two nodes; the rod is symmetric about it, so two moments say all).
struct RodInertia {
  double mass_kg = 0.0;
  double axial_kg_m2 = 0.0;       // about the rod's axis
  double transverse_kg_m2 = 0.0;  // about any axis across the rod through its centre
};

// A rod of length `length_m` as a tube with an end cap at each end
// (RodSpec::tube_mass_fraction f of its mass in the tube, the rest in the caps;
// dissertation 7.4: SUPERball's tubes are about 15 % of the robot's mass):
//   tube: a thin-walled cylinder of mass m_t = f m, radius r, length L,
//     axial m_t r^2, transverse m_t (r^2 / 2 + L^2 / 12);
//   each end cap: a solid sphere of mass m_c = (1 - f) m / 2 and radius r,
//     centred at a rod end (L / 2 from the centre),
//     axial 2/5 m_c r^2, transverse 2/5 m_c r^2 + m_c (L / 2)^2 (parallel axis);
// summed. m = rod.mass_kg, r = rod.radius_m. f = 1: a uniform thin-walled
// tube (not a solid cylinder, whose moments are axial m r^2 / 2 and transverse
// m (r^2 / 4 + L^2 / 12)); f = 0: all the mass in the two caps. Plain
// arithmetic: the inputs are assumed valid (validate() checks them).
RodInertia rod_inertia(const RodSpec& rod, double length_m);

}  // namespace icosa::sim::model
