// The rolling world: fixed-speed kinematic robots with a bounded turn per step.
#include "sim/abstract/abstract_world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

namespace icosa::sim::abstract {
namespace {

constexpr double kPi = std::numbers::pi;

AbstractWorldSpec one_robot(double x, double y, double heading) {
  AbstractWorldSpec spec;
  spec.robots = {AbstractRobot{x, y, heading}};
  return spec;
}

TEST(AbstractWorld, RollsStraightAtTheFixedSpeed) {
  AbstractWorldSpec spec = one_robot(10, 20, 0);
  spec.speed_m_s = 2.0;
  spec.step_s = 0.5;
  AbstractWorld world(spec);
  for (int i = 0; i < 4; ++i) world.step();
  EXPECT_DOUBLE_EQ(world.robots()[0].x_m, 14.0);
  EXPECT_DOUBLE_EQ(world.robots()[0].y_m, 20.0);
  EXPECT_DOUBLE_EQ(world.time_s(), 2.0);
  EXPECT_EQ(world.steps(), 4u);
  EXPECT_DOUBLE_EQ(world.velocity_x_m_s(0), 2.0);
  EXPECT_DOUBLE_EQ(world.velocity_y_m_s(0), 0.0);
}

TEST(AbstractWorld, ACalibratedSpeedDependsOnTheHeading) {
  // Four headings: +x 1 m/s, +y 2, -x 3, -y 4; linear in between, periodic.
  AbstractWorldSpec spec = one_robot(25, 25, kPi / 2);
  spec.speed_by_heading_m_s = {1.0, 2.0, 3.0, 4.0};
  spec.step_s = 1.0;
  AbstractWorld world(spec);
  EXPECT_DOUBLE_EQ(world.speed_at(0.0), 1.0);
  EXPECT_DOUBLE_EQ(world.speed_at(kPi), 3.0);
  EXPECT_DOUBLE_EQ(world.speed_at(kPi / 4), 1.5);
  EXPECT_DOUBLE_EQ(world.speed_at(-kPi / 4), 2.5);  // between -y (4) and +x (1)
  EXPECT_DOUBLE_EQ(world.speed_at(2 * kPi + kPi / 2), 2.0);
  world.step();
  EXPECT_NEAR(world.robots()[0].y_m, 27.0, 1e-12);  // heading +y: 2 m in one second
  world.set_turn(0, kPi / 2);
  spec.max_turn_rad = kPi;
  AbstractWorld turning(spec);
  turning.set_turn(0, kPi / 2);  // now heading -x: 3 m/s
  turning.step();
  EXPECT_NEAR(turning.robots()[0].x_m, 22.0, 1e-12);
  spec.speed_by_heading_m_s = {1.0, -1.0};
  EXPECT_THROW(AbstractWorld{spec}, std::invalid_argument);
}

TEST(AbstractWorld, TurnsFirstThenRolls) {
  // Quarter turns of pi/2 (max turn pi/2): a unit square back to the start.
  AbstractWorldSpec spec = one_robot(10, 10, 0);
  spec.max_turn_rad = kPi / 2;
  AbstractWorld world(spec);
  world.set_turn(0, kPi / 2);
  world.step();  // heading pi/2, rolls to (10, 11)
  EXPECT_NEAR(world.robots()[0].x_m, 10.0, 1e-12);
  EXPECT_NEAR(world.robots()[0].y_m, 11.0, 1e-12);
  EXPECT_NEAR(world.robots()[0].heading_rad, kPi / 2, 1e-12);
  world.step();  // the turn holds: heading pi, to (9, 11)
  EXPECT_NEAR(world.robots()[0].x_m, 9.0, 1e-12);
  EXPECT_NEAR(world.robots()[0].y_m, 11.0, 1e-12);
  world.step();  // heading -pi/2 (wrapped), to (9, 10)
  EXPECT_NEAR(world.robots()[0].heading_rad, -kPi / 2, 1e-12);
  world.step();  // heading 0, to (10, 10)
  EXPECT_NEAR(world.robots()[0].x_m, 10.0, 1e-12);
  EXPECT_NEAR(world.robots()[0].y_m, 10.0, 1e-12);
  EXPECT_NEAR(world.robots()[0].heading_rad, 0.0, 1e-12);
  world.set_turn(0, 0.0);
  world.step();
  EXPECT_NEAR(world.robots()[0].x_m, 11.0, 1e-12);
  EXPECT_NEAR(world.robots()[0].y_m, 10.0, 1e-12);
}

TEST(AbstractWorld, TurnIsClampedToTheMaximum) {
  AbstractWorldSpec spec = one_robot(25, 25, 0);
  spec.max_turn_rad = 0.3;
  AbstractWorld world(spec);
  world.set_turn(0, 2.0);
  EXPECT_DOUBLE_EQ(world.turn(0), 0.3);
  world.step();
  EXPECT_DOUBLE_EQ(world.robots()[0].heading_rad, 0.3);
  EXPECT_DOUBLE_EQ(world.robots()[0].x_m, 25.0 + std::cos(0.3));
  EXPECT_DOUBLE_EQ(world.robots()[0].y_m, 25.0 + std::sin(0.3));
  world.set_turn(0, -5.0);
  EXPECT_DOUBLE_EQ(world.turn(0), -0.3);
  world.step();
  EXPECT_NEAR(world.robots()[0].heading_rad, 0.0, 1e-15);
}

TEST(AbstractWorld, SteerTowardTurnsByAtMostTheMaximum) {
  AbstractWorldSpec spec = one_robot(25, 25, 0);
  spec.max_turn_rad = 0.5;
  AbstractWorld world(spec);
  world.steer_toward(0, 25, 30);  // straight up: +pi/2, clamped
  EXPECT_DOUBLE_EQ(world.turn(0), 0.5);
  world.steer_toward(0, 25, 20);  // straight down: -pi/2, clamped
  EXPECT_DOUBLE_EQ(world.turn(0), -0.5);
  world.steer_toward(0, 30, 25.5);  // within reach: exact bearing
  EXPECT_DOUBLE_EQ(world.turn(0), std::atan2(0.5, 5.0));
  world.steer_toward(0, 25, 25);  // already there
  EXPECT_DOUBLE_EQ(world.turn(0), 0.0);
  // Behind, slightly left: turns left (the short way), not right.
  world.steer_toward(0, 20, 25.1);
  EXPECT_DOUBLE_EQ(world.turn(0), 0.5);
}

TEST(AbstractWorld, SteerTowardConvergesToAPointAndStaysNearIt) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(0.0, 50.0);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int trial = 0; trial < 20; ++trial) {
    AbstractWorldSpec spec = one_robot(coord(rng), coord(rng), angle(rng));
    AbstractWorld world(spec);
    const double tx = coord(rng);
    const double ty = coord(rng);
    auto gap = [&] { return std::hypot(world.robots()[0].x_m - tx, world.robots()[0].y_m - ty); };
    int steps = 0;
    while (gap() > 1.0 && steps < 200) {
      world.steer_toward(0, tx, ty);
      world.step();
      ++steps;
    }
    ASSERT_LE(gap(), 1.0) << "trial " << trial << " did not arrive";
    // A robot that keeps rolling cannot hover: it overshoots and loops back
    // on its tightest circle, of radius r = reach / (2 sin(turn / 2)) = 2.02 m
    // here (or orbits the point on that circle), so it stays within 2r + reach.
    const double r = 1.0 / (2.0 * std::sin(0.25));
    for (int i = 0; i < 200; ++i) {
      world.steer_toward(0, tx, ty);
      world.step();
      ASSERT_LE(gap(), 2 * r + 1.0) << "trial " << trial << " step " << i;
    }
  }
}

TEST(AbstractWorld, StopsWhereItMeetsTheWallAndTurnsAway) {
  AbstractWorldSpec spec = one_robot(49.5, 10, 0);
  spec.max_turn_rad = kPi / 2;
  AbstractWorld world(spec);
  world.step();  // 1 m east would leave the field: stops at x = 50
  EXPECT_DOUBLE_EQ(world.robots()[0].x_m, 50.0);
  EXPECT_DOUBLE_EQ(world.robots()[0].y_m, 10.0);
  EXPECT_DOUBLE_EQ(world.velocity_x_m_s(0), 0.5);
  world.step();  // still facing the wall: stays
  EXPECT_DOUBLE_EQ(world.robots()[0].x_m, 50.0);
  EXPECT_DOUBLE_EQ(world.velocity_x_m_s(0), 0.0);
  world.set_turn(0, kPi / 2);  // turns to face north, along the wall
  world.step();
  EXPECT_NEAR(world.robots()[0].x_m, 50.0, 1e-12);
  EXPECT_NEAR(world.robots()[0].y_m, 11.0, 1e-12);
}

TEST(AbstractWorld, DiagonalRollIsCutAtTheBorderNotSlidAlongIt) {
  // Heading 45 degrees toward the corner region: 0.2 m from the top wall.
  AbstractWorldSpec spec = one_robot(10, 49.8, kPi / 4);
  AbstractWorld world(spec);
  world.step();
  EXPECT_DOUBLE_EQ(world.robots()[0].y_m, 50.0);
  EXPECT_NEAR(world.robots()[0].x_m, 10.2, 1e-12) << "moved along its heading, cut at y = 50";
}

TEST(AbstractWorld, NeverLeavesTheFieldUnderRandomTurns) {
  AbstractWorldSpec spec;
  spec.width_m = 8;
  spec.height_m = 5;
  spec.speed_m_s = 1.5;
  for (int i = 0; i < 6; ++i) spec.robots.push_back(AbstractRobot{1.0 + i, 2.5, 0.7 * i});
  AbstractWorld world(spec);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> turn(-1.0, 1.0);
  for (int s = 0; s < 2000; ++s) {
    for (std::size_t r = 0; r < world.size(); ++r) world.set_turn(r, turn(rng));
    world.step();
    for (const AbstractRobot& robot : world.robots()) {
      ASSERT_GE(robot.x_m, 0.0);
      ASSERT_LE(robot.x_m, 8.0);
      ASSERT_GE(robot.y_m, 0.0);
      ASSERT_LE(robot.y_m, 5.0);
      ASSERT_GT(robot.heading_rad, -kPi);
      ASSERT_LE(robot.heading_rad, kPi);
    }
  }
}

TEST(AbstractWorld, StoppedRobotNeitherTurnsNorRolls) {
  AbstractWorldSpec spec = one_robot(5, 5, 1.0);
  spec.robots.push_back(AbstractRobot{20, 20, 0});
  AbstractWorld world(spec);
  world.set_turn(0, 0.2);
  world.stop(0, true);
  EXPECT_TRUE(world.stopped(0));
  world.step();
  world.step();
  EXPECT_DOUBLE_EQ(world.robots()[0].x_m, 5.0);
  EXPECT_DOUBLE_EQ(world.robots()[0].y_m, 5.0);
  EXPECT_DOUBLE_EQ(world.robots()[0].heading_rad, 1.0);
  EXPECT_DOUBLE_EQ(world.velocity_x_m_s(0), 0.0);
  EXPECT_DOUBLE_EQ(world.robots()[1].x_m, 22.0) << "the other robot rolls on";
  world.stop(0, false);
  world.step();
  EXPECT_DOUBLE_EQ(world.robots()[0].heading_rad, 1.2);
  EXPECT_DOUBLE_EQ(world.robots()[0].x_m, 5.0 + std::cos(1.2));
}

TEST(AbstractWorld, ResetRestoresTimeAndClearsTurns) {
  AbstractWorldSpec spec = one_robot(5, 5, 0);
  AbstractWorld world(spec);
  world.set_turn(0, 0.4);
  world.stop(0, true);
  world.step();
  world.reset({AbstractRobot{1, 2, 3 * kPi}, AbstractRobot{3, 4, 0}});
  EXPECT_EQ(world.size(), 2u);
  EXPECT_DOUBLE_EQ(world.time_s(), 0.0);
  EXPECT_EQ(world.steps(), 0u);
  EXPECT_DOUBLE_EQ(world.turn(0), 0.0);
  EXPECT_FALSE(world.stopped(0));
  EXPECT_NEAR(world.robots()[0].heading_rad, kPi, 1e-12) << "heading wrapped";
  world.step();
  EXPECT_NEAR(world.robots()[0].x_m, 0.0, 1e-12);  // rolled west to the wall
  EXPECT_DOUBLE_EQ(world.robots()[1].x_m, 4.0);
  EXPECT_THROW(world.reset({AbstractRobot{-1, 2, 0}}), std::invalid_argument);
  EXPECT_EQ(world.size(), 2u) << "a rejected reset keeps the world";
}

TEST(AbstractWorld, SameCommandsGiveTheSameTrajectory) {
  AbstractWorldSpec spec;
  for (int i = 0; i < 4; ++i) spec.robots.push_back(AbstractRobot{10.0 + i, 10, 0.3 * i});
  AbstractWorld a(spec), b(spec);
  for (int s = 0; s < 300; ++s) {
    for (std::size_t r = 0; r < 4; ++r) {
      a.steer_toward(r, 40, 40);
      b.steer_toward(r, 40, 40);
    }
    a.step();
    b.step();
  }
  for (std::size_t r = 0; r < 4; ++r) {
    EXPECT_EQ(a.robots()[r].x_m, b.robots()[r].x_m);
    EXPECT_EQ(a.robots()[r].heading_rad, b.robots()[r].heading_rad);
  }
}

TEST(AbstractWorld, RejectsBadSpecs) {
  AbstractWorldSpec spec = one_robot(60, 5, 0);
  EXPECT_THROW(AbstractWorld{spec}, std::invalid_argument);
  spec = one_robot(5, 5, 0);
  spec.step_s = 0.0;
  EXPECT_THROW(AbstractWorld{spec}, std::invalid_argument);
  spec = one_robot(5, 5, 0);
  spec.speed_m_s = -1.0;
  EXPECT_THROW(AbstractWorld{spec}, std::invalid_argument);
  spec = one_robot(5, 5, 0);
  spec.width_m = 0.0;
  EXPECT_THROW(AbstractWorld{spec}, std::invalid_argument);
}

TEST(WrapAngle, MapsIntoTheHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_angle(0.5), 0.5);
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(-5 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(7.0), 7.0 - 2 * kPi, 1e-12);
}

}  // namespace
}  // namespace icosa::sim::abstract
