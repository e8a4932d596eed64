// Faults and noise take effect exactly when they are due, however often the
// world is read (issue 9).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "sim/world/world.hpp"
#include "tests/sim/world/world_fixtures.hpp"

namespace icosa::sim::world {
namespace {

using testing::single_robot_world;
using testing::superball;

double total_mass(const World& world) {
  double mass = 0.0;
  for (const auto& rod : world.spec().robots[0].model.rods) mass += rod.mass_kg;
  return mass;
}

// Floating (no gravity, no contact), so momentum changes only by impulses.
WorldSpec floating() { return single_robot_world(superball(0.0), 5.0, false); }

TEST(Faults, AnImpulseDueRightAfterAReadIsAppliedOnce) {
  // Due at the step that starts at t = 0.1 s (step 100 at 1 ms).
  // 0.01 and 0.014: times where 9 * 0.001 + 0.001 and 10 * 0.001 differ in the
  // last bit, so a window end of `now + step` overlapped the next window.
  for (const double due : {0.1, 0.1 - 0.0004, 0.1 + 0.0004, 0.01, 0.014, 0.003}) {
    World world(floating());
    world.schedule_impulse(ScheduledImpulse{0, due, geometry::Vec3{3.6, 0.0, 0.0}});
    const double expected = 3.6 / total_mass(world);
    for (int i = 0; i < 300; ++i) {
      const RobotReading before = world.read(0);  // a read on every step
      world.step();
      const RobotReading after = world.read(0);
      const double change = after.velocity_m_s.x - before.velocity_m_s.x;
      const bool due_now = due >= before.time_s && due < after.time_s;
      ASSERT_NEAR(change, due_now ? expected : 0.0, 1e-9)
          << "step from t = " << before.time_s << " (impulse due at " << due << ")";
    }
    EXPECT_NEAR(world.read(0).velocity_m_s.x, expected, 1e-9) << "applied exactly once";
  }
}

TEST(Faults, ReadingEveryStepDoesNotChangeTheRun) {
  World read_often(floating()), read_never(floating());
  for (World* w : {&read_often, &read_never}) {
    w->schedule_impulse(ScheduledImpulse{0, 0.05, geometry::Vec3{0.0, 2.0, 1.0}});
    w->set_targets(0, std::vector<double>(24, 0.8));
  }
  for (int i = 0; i < 200; ++i) {
    if (i == 120) {
      read_often.disable_muscle(0, 5);
      read_never.disable_muscle(0, 5);
    }
    (void)read_often.read(0);
    read_often.step();
    (void)read_often.read(0);
    read_never.step();
  }
  const RobotReading a = read_often.read(0), b = read_never.read(0);
  for (int n = 0; n < 12; ++n) {
    EXPECT_EQ(a.nodes_m[n].x, b.nodes_m[n].x) << "node " << n;
    EXPECT_EQ(a.nodes_m[n].y, b.nodes_m[n].y) << "node " << n;
  }
}

TEST(Faults, ReadingEveryStepDoesNotChangeARunOnTheGround) {
  // Friction anchors are found in each force evaluation and committed by the
  // step: a read in between must not move them. A robot dropped onto a 10 %
  // slope, pulling a muscle so that contacts stick, slip and re-anchor.
  WorldSpec spec = single_robot_world(superball(), 0.7);
  spec.terrain = std::make_shared<InclineTerrain>(std::atan(0.1));
  World read_often(spec), read_never(spec);
  std::vector<double> targets(24, 0.9);
  targets[3] = 0.5;
  for (World* w : {&read_often, &read_never}) w->set_targets(0, targets);
  for (int i = 0; i < 3000; ++i) {
    (void)read_often.read(0);
    read_often.step();
    read_never.step();
  }
  const RobotReading a = read_often.read(0), b = read_never.read(0);
  ASSERT_GE(testing::contact_count(a), 2) << "on the ground";
  for (int n = 0; n < 12; ++n) {
    EXPECT_EQ(a.nodes_m[n].x, b.nodes_m[n].x) << "node " << n;
    EXPECT_EQ(a.nodes_m[n].z, b.nodes_m[n].z) << "node " << n;
  }
}

TEST(Faults, ADisabledMuscleStopsPullingOnItsStep) {
  World world(floating());
  (void)world.read(0);
  world.advance(0.2);
  const RobotReading before = world.read(0);
  ASSERT_GT(before.muscles[5].tension_n, 10.0);
  world.disable_muscle(0, 5);
  // The step after a read: its force is gone from this step's accelerations.
  World reference(floating());
  reference.advance(0.2);
  reference.disable_muscle(0, 5);
  world.step();
  reference.step();
  EXPECT_EQ(world.read(0).muscles[5].tension_n, 0.0);
  EXPECT_EQ(world.read(0).nodes_m[0].x, reference.read(0).nodes_m[0].x);
  // Acting late would leave the muscle's pull in that one step: compare with
  // a world where it breaks a step later.
  World late(floating());
  late.advance(0.201);
  late.disable_muscle(0, 5);
  EXPECT_NE(world.read(0).nodes_m[1].x, late.read(0).nodes_m[1].x);  // node 1 is on muscle 5
}

// Rest-length change of muscle i over one step.
double change_in_step(World& world, std::size_t i) {
  const double before = world.read(0).muscles[i].rest_length_m;
  world.step();
  return world.read(0).muscles[i].rest_length_m - before;
}

TEST(Noise, EachMusclesNoiseIsHeldForAControlPeriod) {
  WorldSpec spec = floating();
  spec.actuation_noise_percent = 50.0;
  World world(spec);
  const double nominal = world.spec().robots[0].model.motor.speed_m_s * spec.step_s;
  std::vector<double> changes;
  for (int period = 0; period < 6; ++period) {
    // Far targets, so that every motor runs for the whole period.
    world.set_targets(0, std::vector<double>(24, period % 2 == 0 ? 0.6 : 1.0));
    const double first = change_in_step(world, 3);
    for (int i = 1; i < 50; ++i) {
      ASSERT_DOUBLE_EQ(change_in_step(world, 3), first) << "redrawn inside period " << period;
    }
    changes.push_back(std::abs(first));
    EXPECT_GE(std::abs(first), 0.5 * nominal - 1e-15);
    EXPECT_LE(std::abs(first), 1.5 * nominal + 1e-15);
  }
  std::sort(changes.begin(), changes.end());
  EXPECT_GT(changes.back() - changes.front(), 0.05 * nominal) << "a new draw each period";
}

// Steps (of 40 control periods) on which a motor ran away from its target, at
// `percent` noise; the tension limit is out of reach, so no motor is back-driven.
int runaway_steps(double percent) {
  WorldSpec spec = floating();
  spec.robots[0].model.motor.tension_limit_n = 1e9;
  spec.actuation_noise_percent = percent;
  World world(spec);
  const model::MotorSpec& motor = world.spec().robots[0].model.motor;
  const double nominal = motor.speed_m_s * spec.step_s;
  int away = 0;
  for (int period = 0; period < 40; ++period) {
    world.set_targets(0, std::vector<double>(24, 0.7));
    for (int i = 0; i < 100; ++i) {
      const RobotReading before = world.read(0);
      world.step();
      const RobotReading after = world.read(0);
      for (std::size_t m = 0; m < 24; ++m) {
        const double rest = after.muscles[m].rest_length_m;
        EXPECT_GE(rest, motor.min_rest_length_m);
        EXPECT_LE(rest, motor.max_rest_length_m);
        const double change = rest - before.muscles[m].rest_length_m;
        EXPECT_LE(std::abs(change), 4.0 * nominal + 1e-12) << "at most z (1 + 300/100)";
        if (change > 1e-12 && before.muscles[m].rest_length_m > 0.7) ++away;
      }
    }
  }
  return away;
}

TEST(Noise, ThreeHundredPercentIsDefinedAndStaysInTheMotorsRange) {
  EXPECT_GT(runaway_steps(300.0), 0) << "above 100% a motor sometimes runs away from its target";
  EXPECT_EQ(runaway_steps(0.0), 0);
  EXPECT_EQ(runaway_steps(100.0), 0) << "up to 100% a motor never runs the wrong way";
}

}  // namespace
}  // namespace icosa::sim::world
