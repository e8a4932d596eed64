// rod_inertia(): a thin-walled tube plus two solid-sphere end caps.
#include "sim/model/rod_inertia.hpp"

#include <gtest/gtest.h>

namespace icosa::sim::model {
namespace {

// A superball rod: 3 kg, 1.5 m, 35 mm tube.
RodSpec superball_rod(double tube_mass_fraction) {
  RodSpec rod;
  rod.mass_kg = 3.0;
  rod.radius_m = 0.0175;
  rod.tube_mass_fraction = tube_mass_fraction;
  return rod;
}

TEST(RodInertia, UniformRodIsAThinWalledTube) {
  const RodInertia inertia = rod_inertia(superball_rod(1.0), 1.5);
  const double r2 = 0.0175 * 0.0175;
  EXPECT_DOUBLE_EQ(inertia.mass_kg, 3.0);
  EXPECT_DOUBLE_EQ(inertia.axial_kg_m2, 3.0 * r2);
  EXPECT_DOUBLE_EQ(inertia.transverse_kg_m2, 3.0 * (r2 / 2.0 + 1.5 * 1.5 / 12.0));
  EXPECT_EQ(RodSpec{}.tube_mass_fraction, 1.0) << "models built in code stay uniform rods";
}

TEST(RodInertia, SuperballRodByHand) {
  // f = 0.15: tube 0.45 kg, each cap 1.275 kg.
  // axial: 0.45 r^2 + 2 * 0.4 * 1.275 r^2 = 1.47 r^2 = 4.501875e-4;
  // transverse: 0.45 (r^2/2 + 0.1875) + 2 (0.4 * 1.275 r^2 + 1.275 * 0.5625)
  //   = 0.0844439063 + 1.4346873750 = 1.5191312813.
  const RodInertia inertia = rod_inertia(superball_rod(0.15), 1.5);
  EXPECT_DOUBLE_EQ(inertia.mass_kg, 3.0);
  EXPECT_NEAR(inertia.axial_kg_m2, 4.501875e-4, 1e-15);
  EXPECT_NEAR(inertia.transverse_kg_m2, 1.51913128125, 1e-12);
  // Mass in the caps: 2.7 times the uniform rod's transverse moment, half its axial one.
  const RodInertia uniform = rod_inertia(superball_rod(1.0), 1.5);
  EXPECT_NEAR(inertia.transverse_kg_m2 / uniform.transverse_kg_m2, 2.698, 1e-3);
  EXPECT_NEAR(inertia.axial_kg_m2 / uniform.axial_kg_m2, 0.49, 1e-12);
}

TEST(RodInertia, ParallelAxisAboutAnEnd) {
  // About an axis across the rod through one end, summed part by part, equals
  // the central moment plus m (L/2)^2.
  const double length = 1.2;
  for (const double f : {0.0, 0.15, 0.5, 1.0}) {
    RodSpec rod;
    rod.mass_kg = 2.0;
    rod.radius_m = 0.03;
    rod.tube_mass_fraction = f;
    const double r2 = rod.radius_m * rod.radius_m;
    const double tube = f * rod.mass_kg;
    const double cap = (1.0 - f) * rod.mass_kg / 2.0;
    const double about_end = tube * (r2 / 2.0 + length * length / 3.0)  // tube about its end
                             + 0.4 * cap * r2                           // the cap at that end
                             + 0.4 * cap * r2 + cap * length * length;  // the far cap
    const RodInertia inertia = rod_inertia(rod, length);
    EXPECT_NEAR(inertia.transverse_kg_m2 + rod.mass_kg * length * length / 4.0, about_end, 1e-12)
        << f;
    EXPECT_DOUBLE_EQ(inertia.mass_kg, 2.0) << f;
  }
}

TEST(RodInertia, AllMassInTheCapsTendsToTwoPointMasses) {
  RodSpec rod = superball_rod(0.0);
  rod.radius_m = 1e-6;
  const RodInertia inertia = rod_inertia(rod, 1.5);
  EXPECT_NEAR(inertia.transverse_kg_m2, 3.0 * 0.75 * 0.75, 1e-9);
  EXPECT_NEAR(inertia.axial_kg_m2, 0.0, 1e-9);
}

}  // namespace
}  // namespace icosa::sim::model
