// Rods are capsules that collide with each other, with the terrain along their
// whole shaft, and with other robots' rods (issue 9).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "sim/geometry/segment_closest.hpp"
#include "sim/world/placement.hpp"
#include "sim/world/world.hpp"
#include "tests/sim/world/world_fixtures.hpp"

namespace icosa::sim::world {
namespace {

using testing::axis_angle;

const std::array<double, 4> kIdentity{1.0, 0.0, 0.0, 0.0};

// Three parallel-ish rods stacked in z: A (along x) on top, B (along y)
// crossing under it, C (along x) at the bottom; two cables tie A's ends to
// C's. Shortening them pulls A down onto B, which lies in the way.
model::TensegrityModel stacked_rods() {
  const model::TensegrityModel preset = testing::superball_preset();
  model::TensegrityModel model;
  model.name = "stacked-rods";
  model.nodes = {{-0.75, 0, 0.4}, {0.75, 0, 0.4},   {0, -0.75, 0},
                 {0, 0.75, 0},    {-0.75, 0, -0.4}, {0.75, 0, -0.4}};
  for (int r = 0; r < 3; ++r) {
    model::RodSpec rod = preset.rods[0];
    rod.name = "rod" + std::to_string(r);
    rod.node_a = 2 * r;
    rod.node_b = 2 * r + 1;
    model.rods.push_back(rod);
  }
  for (const auto& [a, b] : {std::pair{0, 4}, std::pair{1, 5}}) {
    model::MuscleSpec m;
    m.node_a = a;
    m.node_b = b;
    m.rest_length_m = 0.8;
    m.damping_n_s_m = 20.0;
    model.muscles.push_back(m);
  }
  model.motor = preset.motor;
  model.motor.min_rest_length_m = 0.01;
  model.motor.tension_limit_n = 1e9;
  model.contact = preset.contact;
  return model;
}

double axis_distance(const RobotReading& r, int a0, int a1, int b0, int b1) {
  return closest_points(r.nodes_m[a0], r.nodes_m[a1], r.nodes_m[b0], r.nodes_m[b1]).distance;
}

TEST(Collisions, ACommandPushingOneRodThroughAnotherCannotPassIt) {
  const model::TensegrityModel model = stacked_rods();
  WorldSpec spec;
  spec.gravity = false;
  spec.robots.push_back(RobotPlacement{model, geometry::Vec3{0, 0, 2}, kIdentity});
  World world(spec);
  world.set_targets(0, {0.02, 0.02});  // A would end 2 cm from C, through B
  const double touching = 2.0 * model.rods[0].radius_m;
  double closest = 1.0;
  for (int i = 0; i < 4000; ++i) {
    world.step();
    const RobotReading r = world.read(0);
    closest = std::min(closest, axis_distance(r, 0, 1, 2, 3));
    ASSERT_GT(r.nodes_m[0].z + r.nodes_m[1].z, r.nodes_m[2].z + r.nodes_m[3].z)
        << "A passed below B at step " << i;
  }
  const RobotReading end = world.read(0);
  EXPECT_GT(closest, touching - 0.004) << "the capsules overlapped by more than 4 mm";
  EXPECT_EQ(end.rod_contacts, 2) << "A rests on B, B on C";
  EXPECT_NEAR(axis_distance(end, 0, 1, 4, 5), 2.0 * touching, 0.006) << "A stopped on B";
}

TEST(Collisions, ARodAcrossABoxEdgeRestsOnTheEdge) {
  WorldSpec spec;
  // A box over x in [-1, 0.5], 0.3 m tall; the rod reaches from x = -0.5 to
  // 1.0, its centre of mass over the box: it rests on its inner end and the edge.
  spec.terrain = std::make_shared<CompositeTerrain>(
      std::make_shared<FlatTerrain>(),
      std::vector<Obstacle>{Obstacle::box(-0.25, 0.0, 1.5, 2.0, 0.3)});
  const model::TensegrityModel rod = testing::single_rod();
  const double r = rod.rods[0].radius_m;
  spec.robots.push_back(RobotPlacement{rod, geometry::Vec3{0.25, 0.0, 0.3 + r + 0.001}, kIdentity});
  World world(spec);
  world.advance(2.0);
  const RobotReading rest = world.read(0);
  EXPECT_EQ(rest.shaft_contacts, 1);
  EXPECT_NEAR(rest.nodes_m[1].z, 0.3 + r, 0.003) << "the outer end sank past the edge";
  EXPECT_NEAR(rest.nodes_m[0].z, 0.3 + r, 0.003);
  EXPECT_LT(std::hypot(rest.velocity_m_s.x, rest.velocity_m_s.z), 1e-3);
}

TEST(Collisions, ARodAcrossAHillCrestRestsOnTheCrest) {
  auto hills = std::make_shared<HillsTerrain>(HillsSpec{});
  // The highest point of the hills, on a 5 cm grid.
  geometry::Vec3 crest{0, 0, -1e9};
  for (double x = -10.0; x <= 10.0; x += 0.05) {
    for (double y = -10.0; y <= 10.0; y += 0.05) {
      const double h = hills->height(x, y);
      if (h > crest.z) crest = geometry::Vec3{x, y, h};
    }
  }
  const model::TensegrityModel rod = testing::single_rod();
  const double r = rod.rods[0].radius_m;
  ASSERT_GT(crest.z - hills->height(crest.x + 0.75, crest.y), 0.01)
      << "the ground under the rod's ends must fall away for the test to mean anything";
  WorldSpec spec;
  spec.terrain = hills;
  spec.robots.push_back(
      RobotPlacement{rod, geometry::Vec3{crest.x, crest.y, crest.z + r + 0.001}, kIdentity});
  World world(spec);
  world.advance(2.0);
  const RobotReading rest = world.read(0);
  EXPECT_EQ(rest.shaft_contacts, 1);
  EXPECT_FALSE(rest.node_in_contact[0] || rest.node_in_contact[1]) << "its ends hang free";
  EXPECT_NEAR(rest.centre_of_mass_m.z, crest.z + r, 0.005) << "it sank through the crest";
}

// Two robots 2 m apart; robot 0 is pushed into robot 1.
WorldSpec two_robots_colliding(unsigned threads) {
  const model::TensegrityModel model = testing::superball_preset();
  WorldSpec spec;
  spec.threads = threads;
  const auto face = face_down_orientation(model, testing::first_equilateral_face(model));
  spec.robots.push_back(RobotPlacement{model, geometry::Vec3{0.0, 0.0, 0.7}, face});
  spec.robots.push_back(RobotPlacement{model, geometry::Vec3{2.0, 0.0, 0.7}, face});
  return spec;
}

double closest_rods_between(const RobotReading& a, const RobotReading& b) {
  double closest = 1e9;
  for (int k = 0; k < 6; ++k) {
    for (int l = 0; l < 6; ++l) {
      closest = std::min(closest, closest_points(a.nodes_m[2 * k], a.nodes_m[2 * k + 1],
                                                 b.nodes_m[2 * l], b.nodes_m[2 * l + 1])
                                      .distance);
    }
  }
  return closest;
}

TEST(Collisions, TwoRobotsRolledIntoEachOtherStayApart) {
  World world(two_robots_colliding(1));
  world.schedule_impulse(ScheduledImpulse{0, 1.0, geometry::Vec3{70.0, 0.0, 0.0}});  // ~3.9 m/s
  const double touching = 2.0 * world.spec().robots[0].model.rods[0].radius_m;
  double closest = 1e9;
  int most_contacts = 0;
  for (int i = 0; i < 3000; ++i) {
    world.step();
    const RobotReading a = world.read(0), b = world.read(1);
    closest = std::min(closest, closest_rods_between(a, b));
    most_contacts = std::max(most_contacts, a.robot_contacts);
    EXPECT_EQ(a.robot_contacts, b.robot_contacts);
  }
  EXPECT_GT(most_contacts, 0) << "they never met: the test is empty";
  EXPECT_GT(closest, touching - 0.01) << "rods of the two robots overlapped by over 1 cm";
  EXPECT_GT(world.read(1).centre_of_mass_m.x, 2.01) << "robot 1 was pushed away";
}

TEST(Collisions, RobotContactGivesTheSameResultOnAnyNumberOfThreads) {
  World one(two_robots_colliding(1)), two(two_robots_colliding(2));
  for (World* w : {&one, &two}) {
    w->schedule_impulse(ScheduledImpulse{0, 0.5, geometry::Vec3{70.0, 0.0, 0.0}});
    w->advance(2.0);
  }
  ASSERT_GT(one.read(1).centre_of_mass_m.x, 2.01) << "robot 1 was never pushed: no contact";
  for (std::size_t r = 0; r < 2; ++r) {
    const RobotReading a = one.read(r), b = two.read(r);
    for (int n = 0; n < 12; ++n) {
      EXPECT_EQ(a.nodes_m[n].x, b.nodes_m[n].x) << "robot " << r << " node " << n;
      EXPECT_EQ(a.nodes_m[n].z, b.nodes_m[n].z) << "robot " << r << " node " << n;
    }
  }
}

// A superball dropped with one end of its base face over a low box: that end
// lands on the box (an obstacle contact), the other ends on the ground (not).
TEST(Collisions, ReadingsTellObstacleContactsFromGroundContacts) {
  const model::TensegrityModel model = testing::superball_preset();
  const WorldSpec flat = testing::single_robot_world(model, 0.75);
  const RobotReading start = World(flat).read(0);
  std::size_t lowest = 0;
  for (std::size_t n = 0; n < start.nodes_m.size(); ++n) {
    if (start.nodes_m[n].z < start.nodes_m[lowest].z) lowest = n;
  }
  // The box begins 10 cm short of the lowest end (toward -x) and reaches far to +x.
  const double box_from_x = start.nodes_m[lowest].x - 0.1;
  WorldSpec on_box = flat;
  on_box.terrain = std::make_shared<CompositeTerrain>(
      std::make_shared<FlatTerrain>(),
      std::vector<Obstacle>{Obstacle::box(box_from_x + 1.5, 0.0, 3.0, 4.0, 0.05)});

  World world(on_box), ground(flat);
  world.advance(1.0);
  ground.advance(1.0);
  const RobotReading r = world.read(0);
  ASSERT_TRUE(r.node_in_contact[lowest]);
  EXPECT_TRUE(r.node_on_obstacle[lowest]) << "the end on the box";
  const double radius = model.rods[0].radius_m;
  int on_obstacle = 0, on_ground = 0;
  for (std::size_t n = 0; n < r.nodes_m.size(); ++n) {
    if (r.node_on_obstacle[n]) {
      ++on_obstacle;
      EXPECT_TRUE(r.node_in_contact[n]) << "node " << n;
      EXPECT_GT(r.nodes_m[n].x, box_from_x - radius) << "node " << n << " is off the box";
    } else if (r.node_in_contact[n]) {
      ++on_ground;
      EXPECT_LT(r.nodes_m[n].x, box_from_x) << "node " << n << " touches the box";
    }
  }
  EXPECT_GT(on_ground, 0) << "the test means nothing unless some end stands on the ground";
  EXPECT_GE(r.obstacle_contacts, on_obstacle);

  const RobotReading g = ground.read(0);
  EXPECT_GE(testing::contact_count(g), 3);
  EXPECT_EQ(g.obstacle_contacts, 0);
  for (const bool b : g.node_on_obstacle) EXPECT_FALSE(b);
}

}  // namespace
}  // namespace icosa::sim::world
