// The stick-slip friction law on its own: holds to mu_s Fn, slides at mu_d Fn.
#include "sim/world/stick_slip_friction.hpp"

#include "sim/geometry/vec3_math.hpp"

#include <gtest/gtest.h>

namespace icosa::sim::world {
namespace {

const geometry::Vec3 kUp{0.0, 0.0, 1.0};

FrictionParameters parameters() { return FrictionParameters{1.0, 0.8, 1e5, 300.0}; }  // c_t 300

TEST(StickSlipFriction, ATouchdownIsAnchoredWhereItLanded) {
  const FrictionResult r =
      stick_slip_friction(parameters(), FrictionAnchor{}, {1, 2, 0}, {0, 0, 0}, kUp, 100.0);
  EXPECT_TRUE(r.anchor.active);
  EXPECT_FALSE(r.anchor.slipping);
  EXPECT_DOUBLE_EQ(r.anchor.world.x, 1.0);
  EXPECT_DOUBLE_EQ(r.anchor.world.y, 2.0);
  EXPECT_DOUBLE_EQ(norm(r.force), 0.0);
}

TEST(StickSlipFriction, StickingPullsBackTowardTheAnchorWithTheSpring) {
  const FrictionAnchor anchor{true, false, {0, 0, 0}};
  // 0.5 mm off the anchor: 50 N, within mu_s Fn = 100 N.
  const FrictionResult r =
      stick_slip_friction(parameters(), anchor, {0.0005, 0, 0}, {0, 0, 0}, kUp, 100.0);
  EXPECT_FALSE(r.anchor.slipping);
  EXPECT_NEAR(r.force.x, -50.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.anchor.world.x, 0.0) << "a sticking anchor stays";
}

TEST(StickSlipFriction, OnlyTheTangentialStretchCounts) {
  const FrictionAnchor anchor{true, false, {0, 0, 0}};
  const FrictionResult r =
      stick_slip_friction(parameters(), anchor, {0.0002, 0, 0.01}, {0, 0, 3.0}, kUp, 100.0);
  EXPECT_NEAR(r.force.x, -20.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.force.z, 0.0);
}

TEST(StickSlipFriction, BeyondTheStaticLimitItSlidesAtTheDynamicForce) {
  const FrictionAnchor anchor{true, false, {0, 0, 0}};
  // 2 mm off: a 200 N trial force beats mu_s Fn = 100 N.
  const FrictionResult r =
      stick_slip_friction(parameters(), anchor, {0.002, 0, 0}, {0, 0, 0}, kUp, 100.0);
  EXPECT_TRUE(r.anchor.slipping);
  EXPECT_NEAR(r.force.x, -80.0, 1e-9);
  EXPECT_NEAR(r.force.y, 0.0, 1e-12);
  // Dragged along: the spring alone now pulls with the sliding force.
  EXPECT_NEAR(1e5 * (0.002 - r.anchor.world.x), 80.0, 1e-9);
}

TEST(StickSlipFriction, ADamperAloneCannotBreakAStickingContact) {
  // A touchdown: fast, with little normal force yet. Capped at mu_s Fn, held.
  const FrictionAnchor anchor{true, false, {0, 0, 0}};
  const FrictionResult r =
      stick_slip_friction(parameters(), anchor, {0.0001, 0, 0}, {0, -1.0, 0}, kUp, 50.0);
  EXPECT_FALSE(r.anchor.slipping);
  EXPECT_NEAR(norm(r.force), 50.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.anchor.world.x, 0.0);
}

TEST(StickSlipFriction, ASlipStopsOnceThePullFallsToTheDynamicForce) {
  // Slipping, then at rest with the spring pulling 30 N < mu_d Fn = 40 N.
  const FrictionAnchor anchor{true, true, {0, 0, 0}};
  const FrictionResult r =
      stick_slip_friction(parameters(), anchor, {0.0003, 0, 0}, {0, 0, 0}, kUp, 50.0);
  EXPECT_FALSE(r.anchor.slipping);
  EXPECT_NEAR(r.force.x, -30.0, 1e-9);
}

TEST(StickSlipFriction, SlidingOpposesTheSlipVelocity) {
  const FrictionAnchor anchor{true, true, {0, 0, 0}};
  const FrictionResult r =
      stick_slip_friction(parameters(), anchor, {0, 0, 0}, {0, -1.0, 0}, kUp, 50.0);
  EXPECT_TRUE(r.anchor.slipping);
  EXPECT_NEAR(r.force.y, 40.0, 1e-9);
  EXPECT_NEAR(r.force.x, 0.0, 1e-12);
}

}  // namespace
}  // namespace icosa::sim::world
