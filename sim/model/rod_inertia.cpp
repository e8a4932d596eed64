#include "sim/model/rod_inertia.hpp"

namespace icosa::sim::model {

RodInertia rod_inertia(const RodSpec& rod, double length_m) {
  const double r2 = rod.radius_m * rod.radius_m;
  const double half = 0.5 * length_m;
  const double tube = rod.tube_mass_fraction * rod.mass_kg;
  const double cap = 0.5 * (rod.mass_kg - tube);  // each of the two
  const double cap_own = 0.4 * cap * r2;          // a solid sphere about its centre
  RodInertia inertia;
  inertia.mass_kg = tube + 2.0 * cap;
  inertia.axial_kg_m2 = tube * r2 + 2.0 * cap_own;
  inertia.transverse_kg_m2 =
      tube * (0.5 * r2 + length_m * length_m / 12.0) + 2.0 * (cap_own + cap * half * half);
  return inertia;
}

}  // namespace icosa::sim::model
