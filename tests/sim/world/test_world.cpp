// Physics invariants of the Simbody world; each fails for a wrong model.
#include "sim/world/world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "sim/world/placement.hpp"
#include "tests/sim/world/world_fixtures.hpp"

namespace icosa::sim::world {
namespace {

using testing::contact_count;
using testing::first_equilateral_face;
using testing::single_robot_world;
using testing::superball;
using testing::total_energy;

TEST(World, DroppedRobotSettlesOnAHullFaceWithThreeContacts) {
  // Muscle damping 300 N s/m: with the preset's 10 % of critical the body
  // keeps a vertical ringing (~1.2 Hz, ~2 cm) for some 20 s (docs/sim.md).
  World world(single_robot_world(superball(300.0), 0.7));
  world.advance(4.0);
  const RobotReading r = world.read(0);
  EXPECT_EQ(contact_count(r), 3);
  EXPECT_GE(r.base_face, 0);
  const double speed = std::hypot(r.velocity_m_s.x, r.velocity_m_s.y, r.velocity_m_s.z);
  EXPECT_LT(speed, 0.01) << "not at rest";
  const RobotReading later = (world.advance(1.0), world.read(0));
  EXPECT_EQ(later.base_face, r.base_face) << "still on the same face a second later";
  EXPECT_LT(std::hypot(later.centre_of_mass_m.x - r.centre_of_mass_m.x,
                       later.centre_of_mass_m.y - r.centre_of_mass_m.y),
            0.01)
      << "it does not creep away";
  // The centre rests at about the face's distance from it, minus compression.
  EXPECT_GT(r.centre_of_mass_m.z, 0.3);
  EXPECT_LT(r.centre_of_mass_m.z, 0.8);
  double weight = 0.0, support = 0.0;
  for (const auto& rod : world.spec().robots[0].model.rods) weight += rod.mass_kg * 9.81;
  for (const double f : r.node_contact_force_n) support += f;
  EXPECT_NEAR(support, weight, 0.02 * weight) << "the contacts carry the weight";
}

TEST(World, EnergyNeverRisesWithoutDampingOrActuation) {
  model::TensegrityModel model = superball(0.0);
  model.motor.tension_limit_n = 1e9;  // no actuation: the motors never give cable
  World world(single_robot_world(model, 0.8));
  const double start = total_energy(world.read(0));
  double highest = start;
  for (int i = 0; i < 3000; ++i) {
    world.step();
    if (i % 10 == 0) highest = std::max(highest, total_energy(world.read(0)));
  }
  // Contact dissipation and friction only remove energy; semi-explicit Euler
  // adds bounded oscillation. Bound: 0.5% of the starting energy.
  EXPECT_LE(highest - start, 0.005 * std::abs(start)) << "start " << start << " J";
}

TEST(World, FloatingRobotConservesEnergyInZeroGravity) {
  model::TensegrityModel model = superball(0.0);
  model.muscles[0].rest_length_m = 0.75;  // out of equilibrium: the shape oscillates
  model.motor.tension_limit_n = 1e9;      // no motor work: nothing may be released
  World world(single_robot_world(model, 5.0, false));
  const double start = total_energy(world.read(0));
  ASSERT_GT(start, 1.0);
  double worst = 0.0, most_kinetic = 0.0;
  for (int i = 0; i < 5000; ++i) {
    world.step();
    if (i % 5 == 0) {
      const RobotReading r = world.read(0);
      worst = std::max(worst, std::abs(total_energy(r) - start));
      most_kinetic = std::max(most_kinetic, r.kinetic_energy_j);
    }
  }
  EXPECT_GT(most_kinetic, 0.05 * start) << "nothing moved: the test would be empty";
  // Stated bound: semi-explicit Euler keeps the energy error bounded (it
  // oscillates with the shape, about (omega dt)/2), here within 2.5% of the
  // energy over 5 s at 1 ms steps.
  EXPECT_LE(worst, 0.025 * start) << "start " << start << " J";
}

TEST(World, MotorMovesRestLengthAtItsSpeedAndStopsAtTarget) {
  const model::TensegrityModel model = superball();
  World world(single_robot_world(model, 5.0, false));
  const double speed = model.motor.speed_m_s;
  const double start = model.muscles[3].rest_length_m;
  const double target = start - 0.1;
  std::vector<double> targets(24, 0.0);
  targets[3] = target;
  world.set_targets(0, targets, 1u << 3);
  const int steps_needed = static_cast<int>(std::ceil(0.1 / (speed * 0.001)));
  for (int i = 1; i <= steps_needed + 200; ++i) {
    world.step();
    const RobotReading r = world.read(0);
    const double expected = std::max(target, start - speed * 0.001 * i);
    ASSERT_NEAR(r.muscles[3].rest_length_m, expected, 1e-12) << "step " << i;
    ASSERT_DOUBLE_EQ(r.muscles[4].rest_length_m, model.muscles[4].rest_length_m);
  }
}

// Issue 22: std::clamp lets a NaN through, and one NaN target made every later step throw
// "unstable". The setter refuses a target that is not finite, whole: no target changes.
TEST(World, NonFiniteMotorTargetsAreRefusedAndChangeNothing) {
  const model::TensegrityModel model = superball();
  World world(single_robot_world(model, 5.0, false));
  const double start = model.muscles[3].rest_length_m;
  for (const double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    std::vector<double> targets(24, 0.0);
    targets[2] = start - 0.1;  // a good target before the bad one: not applied either
    targets[3] = bad;
    EXPECT_THROW(world.set_targets(0, targets, (1u << 2) | (1u << 3)), std::invalid_argument)
        << bad;
    targets[2] = bad;  // a bad target whose bit is clear is not a target: accepted
    targets[3] = start - 0.1;
    EXPECT_NO_THROW(world.set_targets(0, targets, 1u << 3)) << bad;
  }
  for (int i = 0; i < 500; ++i) world.step();  // steps on: no NaN got in
  const RobotReading r = world.read(0);
  EXPECT_NEAR(r.muscles[3].rest_length_m, start - 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(r.muscles[2].rest_length_m, model.muscles[2].rest_length_m);
}

TEST(World, CableOverTheTensionLimitIsReleased) {
  model::TensegrityModel model = superball();
  model.motor.tension_limit_n = 60.0;
  World world(single_robot_world(model, 5.0, false));
  std::vector<double> targets(24, 0.0);
  targets[0] = model.motor.min_rest_length_m;
  world.set_targets(0, targets, 1u);
  double shortest = model.muscles[0].rest_length_m;
  bool released = false;
  for (int i = 0; i < 3000 && !released; ++i) {
    world.step();
    const RobotReading r = world.read(0);
    const double rest = r.muscles[0].rest_length_m;
    if (rest > shortest + 1e-9) {
      released = true;  // the motor gave cable although told to pull
      EXPECT_GT(r.muscles[0].tension_n, 0.8 * model.motor.tension_limit_n);
    }
    shortest = std::min(shortest, rest);
  }
  EXPECT_TRUE(released);
  EXPECT_GT(shortest, model.motor.min_rest_length_m) << "the motor reached the target anyway";
}

struct SettledRobot {
  model::TensegrityModel model;
  std::unique_ptr<World> world;
  RobotReading reading;
};

// A robot settled for 3 s on its first equilateral face, motors holding.
SettledRobot settled_robot() {
  model::TensegrityModel model = superball(300.0);  // at rest within the 3 s
  model.motor.tension_limit_n = 1e9;                // a shape study: the motors hold
  auto world = std::make_unique<World>(single_robot_world(model, 0.7));
  world->advance(3.0);
  RobotReading reading = world->read(0);
  return {std::move(model), std::move(world), std::move(reading)};
}

// Index of the first muscle with both ends on (or, with on_face false, off) the face.
int muscle_on_face(const model::TensegrityModel& model, int face_index, bool on_face) {
  const auto& face = model.hull_faces[face_index].nodes;
  auto on = [&](int node) { return std::find(face.begin(), face.end(), node) != face.end(); };
  for (int i = 0; i < 24; ++i) {
    const bool both = on(model.muscles[i].node_a) && on(model.muscles[i].node_b);
    const bool neither = !on(model.muscles[i].node_a) && !on(model.muscles[i].node_b);
    if (on_face ? both : neither) return i;
  }
  return -1;
}

void pull(World& world, int muscle, double rest_length_m) {
  std::vector<double> targets(24, 0.0);
  targets[muscle] = rest_length_m;
  world.set_targets(0, targets, 1u << muscle);
}

// How many of the 23 muscles other than `pulled` shortened / lengthened by
// more than `threshold_m` between two readings.
struct LengthChanges {
  int shorter = 0;
  int longer = 0;
};
// Muscles between two rod ends that rest on the ground are left out: static
// friction holds their ends (until the pull makes one slip), so they say more
// about the contacts than about the structure.
LengthChanges length_changes(const RobotReading& before, const RobotReading& after, int pulled,
                             double threshold_m, const model::TensegrityModel& model) {
  LengthChanges changes;
  for (int i = 0; i < 24; ++i) {
    if (i == pulled) continue;
    const model::MuscleSpec& m = model.muscles[i];
    if (before.node_in_contact[m.node_a] && before.node_in_contact[m.node_b]) continue;
    const double change = after.muscles[i].length_m - before.muscles[i].length_m;
    changes.shorter += change < -threshold_m;
    changes.longer += change > threshold_m;
  }
  return changes;
}

// Figure 4.1: muscle 13 pulled to 0.5 m "while the robot is at the exact same
// orientation": all the others change length, "some of the muscles shorten ...
// and some of the muscles relax". The dissertation's numbering cannot be read
// off its figures, so "13" is our muscle 12 (the 13th, zero-based). With the
// real SUPERball's 500 N/m cables (Table 7.1) the robot is soft enough for the
// nonlinear response the figure shows; rest lengths of 0.7 m prestress it to
// about 110 N so that it stands on a face.
TEST(World, PullingMuscle13ShortensSomeMusclesAndLengthensOthers) {
  constexpr double kSoftRestLengthM = 0.7;
  model::TensegrityModel model = superball(100.0);
  for (auto& muscle : model.muscles) {
    muscle.stiffness_n_m = 500.0;
    muscle.rest_length_m = kSoftRestLengthM;
  }
  World world(single_robot_world(model, 0.7));
  world.advance(5.0);
  const RobotReading before = world.read(0);
  ASSERT_GE(before.base_face, 0);
  constexpr int kPulled = 12;
  pull(world, kPulled, 0.5);
  world.advance(4.0);
  const RobotReading after = world.read(0);
  EXPECT_NEAR(after.muscles[kPulled].rest_length_m, 0.5, 1e-9);
  EXPECT_EQ(after.base_face, before.base_face) << "the same orientation";
  const LengthChanges changes = length_changes(before, after, kPulled, 1e-4, model);
  // Of the 20 muscles not between two resting rod ends, all but at most one
  // change by more than 0.1 mm (measured: 19).
  EXPECT_GE(changes.shorter + changes.longer, 19) << "the other muscles change length";
  EXPECT_GE(changes.shorter, 3);
  EXPECT_GE(changes.longer, 3);
}

// With the stiff 3 kN/m cables of the simulated SUPERball (5.3) the same pull
// stays in the linear regime, where a tensegrity with a single self-stress
// state answers one shortened cable with more tension, and so more length, in
// every other cable: all 23 lengthen. A wrong muscle or contact model breaks
// this (docs/sim.md, "Figure 4.1").
TEST(World, StiffCablesAnswerOnePullByLengtheningAllOthers) {
  SettledRobot robot = settled_robot();
  ASSERT_GE(robot.reading.base_face, 0);
  const int pulled = muscle_on_face(robot.model, robot.reading.base_face, false);
  ASSERT_GE(pulled, 0);
  pull(*robot.world, pulled, 0.5);
  robot.world->advance(4.0);
  const RobotReading after = robot.world->read(0);
  EXPECT_NEAR(after.muscles[pulled].rest_length_m, 0.5, 1e-9);
  EXPECT_EQ(after.base_face, robot.reading.base_face) << "the same orientation";
  const LengthChanges changes = length_changes(robot.reading, after, pulled, 1e-3, robot.model);
  EXPECT_GE(changes.longer, 19) << "of the 20 not between two resting rod ends";
  EXPECT_EQ(changes.shorter, 0);
}

// Shortening a muscle of the base face tips the robot onto a neighbouring
// face (the "flop" of chapter 5). Here it tips over a rod end of the old face
// (one shared node), not over the shortened edge.
TEST(World, ShorteningABaseEdgeFlopsOntoTheNeighbouringFace) {
  SettledRobot robot = settled_robot();
  const int base = robot.reading.base_face;
  ASSERT_GE(base, 0);
  const int edge = muscle_on_face(robot.model, base, true);
  ASSERT_GE(edge, 0);
  pull(*robot.world, edge, 0.5);
  robot.world->advance(4.0);
  const RobotReading after = robot.world->read(0);
  ASSERT_GE(after.base_face, 0) << "it lands on a face";
  EXPECT_NE(after.base_face, base) << "it flopped";
  const auto& old_face = robot.model.hull_faces[base].nodes;
  int shared = 0;
  for (const int node : robot.model.hull_faces[after.base_face].nodes) {
    shared += std::find(old_face.begin(), old_face.end(), node) != old_face.end();
  }
  EXPECT_GE(shared, 1) << "the new face touches the old one: a flop, not a roll";
}

// The equilateral base face is a three-fold symmetry axis of the robot: a turn
// of 120 degrees about the vertical maps the robot onto itself, node i onto
// node P(i). Pulling muscle P(e) must then do what pulling e does, turned by
// 120 degrees: the same flop in the symmetric orientation.
TEST(World, TheSameFlopInASymmetricOrientation) {
  model::TensegrityModel model = superball(100.0);
  model.motor.tension_limit_n = 1e9;
  const WorldSpec spec = single_robot_world(model, 0.7);
  World probe(spec);
  const RobotReading start = probe.read(0);
  const double c = std::cos(2.0 * M_PI / 3.0), s = std::sin(2.0 * M_PI / 3.0);
  const geometry::Vec3 centre = start.centre_of_mass_m;
  auto turn = [&](const geometry::Vec3& p) {  // 120 degrees about the vertical through the centre
    const double x = p.x - centre.x, y = p.y - centre.y;
    return geometry::Vec3{centre.x + c * x - s * y, centre.y + s * x + c * y, p.z};
  };
  std::vector<int> image(12, -1);
  for (int i = 0; i < 12; ++i) {
    const geometry::Vec3 q = turn(start.nodes_m[i]);
    for (int j = 0; j < 12; ++j) {
      if (distance(q, start.nodes_m[j]) < 1e-6) image[i] = j;
    }
    ASSERT_GE(image[i], 0) << "node " << i << " has no symmetric partner";
  }
  auto muscle_between = [&](int a, int b) {
    for (int m = 0; m < 24; ++m) {
      const auto& muscle = model.muscles[m];
      if ((muscle.node_a == a && muscle.node_b == b) ||
          (muscle.node_a == b && muscle.node_b == a)) {
        return m;
      }
    }
    return -1;
  };
  const int base = muscle_on_face(model, first_equilateral_face(model), true);
  const int mirrored =
      muscle_between(image[model.muscles[base].node_a], image[model.muscles[base].node_b]);
  ASSERT_GE(mirrored, 0);
  ASSERT_NE(mirrored, base);

  auto flop = [&](int muscle) {
    World world(spec);
    pull(world, muscle, 0.5);
    world.advance(4.0);
    return world.read(0);
  };
  const RobotReading a = flop(base);
  const RobotReading b = flop(mirrored);
  ASSERT_GE(a.base_face, 0);
  ASSERT_NE(a.base_face, first_equilateral_face(model)) << "it flopped";
  const geometry::Vec3 a_turned = turn(a.centre_of_mass_m);
  EXPECT_NEAR(b.centre_of_mass_m.x, a_turned.x, 1e-3);
  EXPECT_NEAR(b.centre_of_mass_m.y, a_turned.y, 1e-3);
  EXPECT_NEAR(b.centre_of_mass_m.z, a.centre_of_mass_m.z, 1e-3);
  for (int i = 0; i < 12; ++i) {
    EXPECT_EQ(b.node_in_contact[image[i]], a.node_in_contact[i]) << "node " << i;
  }
}

TEST(World, NRobotsMoveExactlyAsEachDoesAlone) {
  const model::TensegrityModel model = superball(30.0);
  WorldSpec both;
  WorldSpec first_spec = single_robot_world(model, 0.7);
  both.robots.push_back(first_spec.robots[0]);
  both.robots.push_back(
      RobotPlacement{model, geometry::Vec3{10, 3, 0.9}, testing::axis_angle(0.6, 0.0, 0.8, 0.7)});
  World together(both);
  World first(first_spec);
  WorldSpec second_spec;
  second_spec.robots.push_back(both.robots[1]);
  World second(second_spec);
  std::vector<double> targets(24, 0.0);
  targets[5] = 0.7;
  for (World* w : {&together, &second}) w->set_targets(w->robot_count() - 1, targets, 1u << 5);
  for (int i = 0; i < 1500; ++i) {
    together.step();
    first.step();
    second.step();
  }
  const RobotReading a = together.read(0), b = together.read(1);
  const RobotReading a_alone = first.read(0), b_alone = second.read(0);
  for (int n = 0; n < 12; ++n) {
    EXPECT_NEAR(a.nodes_m[n].x, a_alone.nodes_m[n].x, 1e-9);
    EXPECT_NEAR(a.nodes_m[n].z, a_alone.nodes_m[n].z, 1e-9);
    EXPECT_NEAR(b.nodes_m[n].x, b_alone.nodes_m[n].x, 1e-9);
    EXPECT_NEAR(b.nodes_m[n].y, b_alone.nodes_m[n].y, 1e-9);
  }
}

TEST(World, ThreadsDoNotChangeTheResult) {
  const model::TensegrityModel model = superball(30.0);
  WorldSpec spec;
  for (int i = 0; i < 5; ++i) {
    spec.robots.push_back(
        RobotPlacement{model, geometry::Vec3{4.0 * i, 0, 0.7},
                       face_down_orientation(model, static_cast<std::size_t>(i))});
  }
  spec.actuation_noise_percent = 30.0;
  WorldSpec threaded = spec;
  threaded.threads = 2;
  World one(spec), two(threaded);
  std::vector<double> targets(24, 0.7);
  for (std::size_t r = 0; r < 5; ++r) {
    one.set_targets(r, targets);
    two.set_targets(r, targets);
  }
  one.advance(0.8);
  two.advance(0.8);
  for (std::size_t r = 0; r < 5; ++r) {
    const RobotReading a = one.read(r), b = two.read(r);
    for (int n = 0; n < 12; ++n) {
      EXPECT_EQ(a.nodes_m[n].x, b.nodes_m[n].x) << "robot " << r;
      EXPECT_EQ(a.nodes_m[n].z, b.nodes_m[n].z) << "robot " << r;
    }
    EXPECT_EQ(a.muscles[3].rest_length_m, b.muscles[3].rest_length_m);
  }
}

TEST(World, ScheduledImpulseChangesMomentumByItsSize) {
  World world(single_robot_world(superball(0.0), 5.0, false));  // floating, no gravity
  world.schedule_impulse(ScheduledImpulse{0, 0.1, geometry::Vec3{3.6, 0.0, -1.8}});
  world.advance(0.05);
  EXPECT_NEAR(world.read(0).velocity_m_s.x, 0.0, 1e-12) << "nothing before its time";
  world.advance(0.2);
  const RobotReading r = world.read(0);
  double mass = 0.0;
  for (const auto& rod : world.spec().robots[0].model.rods) mass += rod.mass_kg;
  EXPECT_NEAR(r.velocity_m_s.x, 3.6 / mass, 1e-9);
  EXPECT_NEAR(r.velocity_m_s.z, -1.8 / mass, 1e-9);
  EXPECT_NEAR(r.velocity_m_s.y, 0.0, 1e-9);
}

TEST(World, ResetReplaysTheSameEpisode) {
  WorldSpec spec = single_robot_world(superball(30.0), 0.7);
  spec.actuation_noise_percent = 20.0;
  World world(spec);
  std::vector<double> targets(24, 0.6);
  auto run = [&] {
    world.reset();
    world.set_targets(0, targets);
    world.advance(1.0);
    return world.read(0);
  };
  const RobotReading first = run();
  const RobotReading again = run();
  for (int n = 0; n < 12; ++n) EXPECT_EQ(first.nodes_m[n].x, again.nodes_m[n].x);
  EXPECT_EQ(first.muscles[7].rest_length_m, again.muscles[7].rest_length_m);
}

// The robot as a whole: floating in its symmetric prestressed shape, the fitted
// orientation is the placement's (any turn), and it does not spin.
TEST(World, ReadsBackThePlacementOrientationAtRest) {
  model::TensegrityModel model = superball();
  WorldSpec spec;
  spec.gravity = false;
  const auto orientation = with_yaw(face_down_orientation(model, 5), 0.7);
  spec.robots.push_back(RobotPlacement{model, geometry::Vec3{1, 2, 3}, orientation});
  World world(spec);
  world.advance(0.2);
  const RobotReading r = world.read(0);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(r.orientation[i], orientation[i], 1e-6);
  EXPECT_NEAR(std::hypot(r.angular_velocity_rad_s.x, r.angular_velocity_rad_s.y,
                         r.angular_velocity_rad_s.z),
              0.0, 1e-6);
}

// While the robot flops, the angular velocity (from its angular momentum) is
// the rate at which the fitted orientation turns: w = 2 dq/dt q*.
TEST(World, AngularVelocityIsTheRateOfTurnOfTheOrientation) {
  SettledRobot robot = settled_robot();
  const int edge = muscle_on_face(robot.model, robot.reading.base_face, true);
  pull(*robot.world, edge, 0.5);
  double fastest = 0.0;
  for (int i = 0; i < 40; ++i) {
    robot.world->advance(0.1);
    const RobotReading a = robot.world->read(0);
    robot.world->advance(0.001);
    const RobotReading b = robot.world->read(0);
    const auto& p = a.orientation;
    auto q = b.orientation;
    if (p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3] < 0) {
      for (double& c : q) c = -c;
    }
    const double dt = b.time_s - a.time_s;
    const double d[4] = {(q[0] - p[0]) / dt, (q[1] - p[1]) / dt, (q[2] - p[2]) / dt,
                         (q[3] - p[3]) / dt};
    // vector part of 2 d p*, p* = (w, -x, -y, -z)
    const double wx = 2 * (-d[0] * p[1] + d[1] * p[0] - d[2] * p[3] + d[3] * p[2]);
    const double wy = 2 * (-d[0] * p[2] + d[1] * p[3] + d[2] * p[0] - d[3] * p[1]);
    const double wz = 2 * (-d[0] * p[3] - d[1] * p[2] + d[2] * p[1] + d[3] * p[0]);
    const geometry::Vec3& w = a.angular_velocity_rad_s;
    const double speed = std::hypot(w.x, w.y, w.z);
    fastest = std::max(fastest, speed);
    if (speed < 0.2) continue;  // slow turns are dominated by the robot's deformation
    EXPECT_NEAR(wx, w.x, 0.15 * speed) << "t " << a.time_s;
    EXPECT_NEAR(wy, w.y, 0.15 * speed) << "t " << a.time_s;
    EXPECT_NEAR(wz, w.z, 0.15 * speed) << "t " << a.time_s;
  }
  EXPECT_GT(fastest, 0.5) << "the flop turns the robot";
}

}  // namespace
}  // namespace icosa::sim::world
