// Static friction that holds and dynamic friction at its textbook value, in
// the whole world (issue 9): each test fails for a viscous, creeping model.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "sim/world/placement.hpp"
#include "sim/world/world.hpp"
#include "tests/sim/world/world_fixtures.hpp"

namespace icosa::sim::world {
namespace {

using testing::axis_angle;
using testing::compose;
using testing::first_equilateral_face;

// The incline rising at `angle` toward +x turns the vertical by -angle about y.
std::array<double, 4> tilted_with(double angle, const std::array<double, 4>& q) {
  return compose(axis_angle(0.0, 1.0, 0.0, -angle), q);
}

geometry::Vec3 along_normal(double angle, double distance) {
  return geometry::Vec3{-std::sin(angle) * distance, 0.0, std::cos(angle) * distance};
}

// The superball on a 20 % grade (mu_s 1.0), settled on its first equilateral
// face for 4 s, then watched for 5 s: returns how far the centre of mass and
// the loaded rod ends moved.
struct Creep {
  double body_m = 0.0;
  double contacts_m = 0.0;
};
Creep parked_on_twenty_percent(double muscle_damping) {
  const double angle = std::atan(0.2);
  model::TensegrityModel model = testing::superball_preset();
  for (auto& muscle : model.muscles) muscle.damping_n_s_m = muscle_damping;
  WorldSpec spec;
  spec.terrain = std::make_shared<InclineTerrain>(angle);
  const auto face_down = face_down_orientation(model, first_equilateral_face(model));
  spec.robots.push_back(
      RobotPlacement{model, along_normal(angle, 0.7), tilted_with(angle, face_down)});
  World world(spec);
  world.advance(4.0);
  const RobotReading parked = world.read(0);
  EXPECT_EQ(testing::contact_count(parked), 3);
  Creep creep;
  for (int i = 0; i < 50; ++i) {
    world.advance(0.1);
    const RobotReading now = world.read(0);
    for (std::size_t n = 0; n < now.nodes_m.size(); ++n) {
      if (parked.node_in_contact[n]) {
        creep.contacts_m = std::max(creep.contacts_m, distance(now.nodes_m[n], parked.nodes_m[n]));
      }
    }
    creep.body_m = std::max(creep.body_m, distance(now.centre_of_mass_m, parked.centre_of_mass_m));
  }
  return creep;
}

TEST(Friction, RobotParkedOnATwentyPercentGradeHoldsStill) {
  // With cables damped enough to bring the body to rest within the 4 s
  // (300 N s/m: the preset's 10 % of critical leaves a vertical ringing of
  // about 1.2 Hz for some 20 s, docs/sim.md), nothing moves: neither the body
  // nor a loaded contact. The viscous friction this replaced crept ~3 cm/s.
  const Creep rested = parked_on_twenty_percent(300.0);
  EXPECT_LT(rested.body_m, 0.001) << "the robot crept in 5 s (m)";
  EXPECT_LT(rested.contacts_m, 0.001) << "a loaded contact crept in 5 s (m)";
}

// A rod lying along the fall line of an incline steeper than atan(mu_s) slides
// straight down with a = g (sin a - mu_d cos a), at either step size. (Along the
// fall line a real rod cannot roll either; across it a lone rod of this model
// would still slide, as friction acts on its axis and leaves its spin free.)
void expect_textbook_slide(double step_s) {
  const double angle = 50.0 * M_PI / 180.0;  // tan 50 = 1.19 > mu_s = 1
  const model::TensegrityModel rod = testing::single_rod();
  WorldSpec spec;
  spec.step_s = step_s;
  spec.terrain = std::make_shared<InclineTerrain>(angle);
  const std::array<double, 4> along_x{1.0, 0.0, 0.0, 0.0};  // the rod along the fall line
  spec.robots.push_back(
      RobotPlacement{rod, along_normal(angle, rod.rods[0].radius_m), tilted_with(angle, along_x)});
  World world(spec);
  const geometry::Vec3 down{-std::cos(angle), 0.0, -std::sin(angle)};
  auto speed_down = [&] {
    const geometry::Vec3 v = world.read(0).velocity_m_s;
    return v.x * down.x + v.y * down.y + v.z * down.z;
  };
  world.advance(0.5);
  const double v1 = speed_down();
  world.advance(0.5);
  const double v2 = speed_down();
  const RobotReading r = world.read(0);
  EXPECT_TRUE(r.node_slipping[0] && r.node_slipping[1]);
  const double mu_d = rod.contact.dynamic_friction;
  const double expected = 9.81 * (std::sin(angle) - mu_d * std::cos(angle));
  EXPECT_NEAR((v2 - v1) / 0.5, expected, 0.03 * expected) << "step " << step_s;
  EXPECT_NEAR(r.velocity_m_s.y, 0.0, 1e-6) << "straight down the slope";
}

TEST(Friction, RodSlidesDownASteepInclineAtTheTextbookAcceleration) {
  expect_textbook_slide(0.001);
  expect_textbook_slide(0.0005);
}

TEST(Friction, StaticFrictionHoldsARodWhereSlidingFrictionCouldNot) {
  // tan 40 = 0.84 lies between mu_d = 0.8 and mu_s = 1: a rod at rest stays
  // at rest, but one that slid would keep sliding. Placed at the depth that
  // carries its weight (no touchdown bounce), it must hold.
  const double angle = 40.0 * M_PI / 180.0;
  const model::TensegrityModel rod = testing::single_rod();
  ASSERT_LT(rod.contact.dynamic_friction, std::tan(angle));
  ASSERT_GT(rod.contact.static_friction, std::tan(angle));
  const double sink =
      rod.rods[0].mass_kg * 9.81 * std::cos(angle) / (2.0 * rod.contact.stiffness_n_m);
  WorldSpec spec;
  spec.terrain = std::make_shared<InclineTerrain>(angle);
  spec.robots.push_back(RobotPlacement{rod, along_normal(angle, rod.rods[0].radius_m - sink),
                                       tilted_with(angle, axis_angle(0, 0, 1, M_PI / 2))});
  World world(spec);
  const geometry::Vec3 start = world.read(0).centre_of_mass_m;
  world.advance(5.0);
  const RobotReading end = world.read(0);
  EXPECT_LT(distance(end.centre_of_mass_m, start), 1e-4) << "it slid (m)";
  EXPECT_FALSE(end.node_slipping[0] || end.node_slipping[1]);
}

}  // namespace
// Across the fall line of a 20 degree incline (tan 20 = 0.36 < mu_s), a rod whose friction
// acts on its axis is held (the spin about its axis is free, but nothing drives it), while
// with Bullet-like friction at the contact point (one coefficient, 0.5) it rolls down
// without slipping: its contact point stands still, so its centre moves at its spin times
// its radius.
struct RollOutcome {
  double moved_m = 0.0;           // down the slope in 2 s
  double rolling_mismatch = 0.0;  // |v - omega r| / v at the end
};

RollOutcome rod_across_an_incline(model::ContactSpec::FrictionAt at) {
  const double angle = 20.0 * M_PI / 180.0;
  model::TensegrityModel rod = testing::single_rod();
  rod.contact.friction_at = at;
  rod.contact.static_friction = rod.contact.dynamic_friction = 0.5;
  const double radius = rod.rods[0].radius_m;
  const double sink =
      rod.rods[0].mass_kg * 9.81 * std::cos(angle) / (2.0 * rod.contact.stiffness_n_m);
  WorldSpec spec;
  spec.terrain = std::make_shared<InclineTerrain>(angle);
  spec.robots.push_back(RobotPlacement{rod, along_normal(angle, radius - sink),
                                       tilted_with(angle, axis_angle(0, 0, 1, M_PI / 2))});
  World world(spec);
  const geometry::Vec3 start = world.read(0).centre_of_mass_m;
  world.advance(2.0);
  const geometry::Vec3 down{-std::cos(angle), 0.0, -std::sin(angle)};
  const RodState r = world.rods(0)[0];
  RollOutcome out;
  const geometry::Vec3 moved = world.read(0).centre_of_mass_m - start;
  out.moved_m = moved.x * down.x + moved.y * down.y + moved.z * down.z;
  const double v = norm(r.velocity_m_s), spin = norm(r.angular_velocity_rad_s);
  out.rolling_mismatch = v > 0.0 ? std::abs(v - spin * radius) / v : 1.0;
  return out;
}

TEST(Friction, OnTheAxisARodAcrossASlopeIsHeldAtTheSurfaceItRollsDown) {
  const RollOutcome axis = rod_across_an_incline(model::ContactSpec::FrictionAt::axis);
  EXPECT_LT(std::abs(axis.moved_m), 1e-3) << "friction on the axis holds it";
  const RollOutcome surface = rod_across_an_incline(model::ContactSpec::FrictionAt::surface);
  EXPECT_GT(surface.moved_m, 1.0) << "friction at the contact point lets it roll";
  EXPECT_LT(surface.rolling_mismatch, 0.05) << "rolling, not sliding: v = omega r";
}

}  // namespace icosa::sim::world
