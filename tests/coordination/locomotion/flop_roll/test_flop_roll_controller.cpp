// Flop and roll's controller: the state from what a robot senses, chosen on landing and held
// mid-flop; and the driver that takes it along a route and stops at its end (settled, or at
// once without an approach).
#include "coordination/locomotion/flop_roll/flop_roll_controller.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "coordination/locomotion/flop_roll/flop_roll_driver.hpp"
#include "sim/geometry/vec3_math.hpp"
#include "sim/world/placement.hpp"
#include "tests/coordination/locomotion/flop_roll/distinct_policy.hpp"

namespace icosa::coordination::locomotion::flop_roll {
namespace {

// A robot at the origin resting on `face` (turned face down).
FlopRollSensing on_face(const sim::model::TensegrityModel& model, int face) {
  FlopRollSensing s;
  s.node_in_contact.assign(model.nodes.size(), false);
  for (const int n : model.hull_faces[face].nodes) s.node_in_contact[n] = true;
  s.orientation = sim::world::face_down_orientation(model, static_cast<std::size_t>(face));
  return s;
}

// A goal 10 m out over side k of `face`, for that robot, in the world.
sim::geometry::Vec3 goal_over(const sim::model::TensegrityModel& model, int face, int k) {
  const auto& v = model.hull_faces[face].nodes;
  const sim::geometry::Vec3 centre =
      (1.0 / 3.0) * (model.nodes[v[0]] + model.nodes[v[1]] + model.nodes[v[2]]);
  const sim::geometry::Vec3 out_model =
      0.5 * (model.nodes[v[k]] + model.nodes[v[(k + 1) % 3]]) - centre;
  sim::geometry::Vec3 out = sim::geometry::rotate(on_face(model, face).orientation, out_model);
  out.z = 0.0;
  return (10.0 / sim::geometry::norm(out)) * out;
}

TEST(FlopRollController, NothingIsCommandedBeforeTheRobotRestsOnAFace) {
  const auto model = sim::model::load_model_preset("superball");
  FlopRollController controller(distinct_policy(model));
  FlopRollSensing airborne;
  airborne.node_in_contact.assign(12, false);
  EXPECT_FALSE(controller.update(airborne, {10, 0, 0}));
  EXPECT_FALSE(controller.state());
}

TEST(FlopRollController, TheStateIsChosenOnLandingAndHeldUntilTheNextFace) {
  const auto model = sim::model::load_model_preset("superball");
  const auto policy = distinct_policy(model);
  FlopRollController controller(policy);
  const int face = static_cast<int>(sim::world::first_equilateral_face(model));
  const sim::geometry::Vec3 goal = goal_over(model, face, 0);
  const auto first = controller.update(on_face(model, face), goal);
  ASSERT_TRUE(first);
  const FlopState chosen = *controller.state();
  const auto& v = model.hull_faces[face].nodes;
  EXPECT_EQ(chosen, (FlopState{v[0], v[1], v[2]})) << "over side 0, toward the goal";
  EXPECT_EQ(*first, policy->targets(chosen));
  EXPECT_EQ(controller.faces_entered(), 1u);

  // Mid-flop (two contacts) and tilted: the same state and targets.
  FlopRollSensing mid = on_face(model, face);
  mid.node_in_contact[v[2]] = false;
  mid.orientation = {std::cos(0.4), std::sin(0.4), 0.0, 0.0};
  EXPECT_EQ(*controller.update(mid, goal), *first);
  // Still on the same face toward the same goal, however it tilts: held.
  FlopRollSensing tilted = on_face(model, face);
  tilted.orientation = {std::cos(0.5), 0.0, 0.0, std::sin(0.5)};
  EXPECT_EQ(*controller.update(tilted, goal), *first);
  EXPECT_EQ(*controller.state(), chosen);
  EXPECT_EQ(controller.faces_entered(), 1u);

  // The goal moves: the side is chosen again.
  controller.update(on_face(model, face), goal_over(model, face, 1));
  EXPECT_EQ(*controller.state(), (FlopState{v[1], v[2], v[0]}));

  // Another face: the state there, over the side toward the goal.
  const int next = (face + 7) % 20;
  controller.update(on_face(model, next), goal_over(model, next, 2));
  EXPECT_EQ(*controller.state(),
            flop_state_toward(model, next,
                              sim::geometry::unrotate(on_face(model, next).orientation,
                                                      goal_over(model, next, 2))));
  EXPECT_EQ(controller.faces_entered(), 2u);
}

// Four rod ends down, one more than a face. On open ground that is a flop under way: the state
// holds (the fallback firing here cut the shipped gait from 36.2 m to 25.7 m, commit 167ca0e).
// Leaning on an obstacle or another robot, the face under it is found from the orientation.
TEST(FlopRollController, FourContactsChooseAFaceOnlyWhenTheRobotLeans) {
  const auto model = sim::model::load_model_preset("superball");
  const int face = static_cast<int>(sim::world::first_equilateral_face(model));
  const int next = (face + 7) % 20;
  const auto& v = model.hull_faces[next].nodes;
  FlopRollSensing four = on_face(model, next);
  for (std::size_t n = 0; n < four.node_in_contact.size(); ++n) {
    if (n != static_cast<std::size_t>(v[0]) && n != static_cast<std::size_t>(v[1]) &&
        n != static_cast<std::size_t>(v[2])) {
      four.node_in_contact[n] = true;  // one rod end more
      break;
    }
  }
  for (const bool leaning : {false, true}) {
    FlopRollController controller(distinct_policy(model));
    controller.update(on_face(model, face), goal_over(model, face, 0));
    const FlopState before = *controller.state();
    four.leaning = leaning;
    controller.update(four, goal_over(model, face, 0));
    if (leaning) {
      EXPECT_EQ(controller.face(), next) << "the face turned down, found from the orientation";
      EXPECT_EQ(controller.faces_entered(), 2u);
    } else {
      EXPECT_EQ(controller.face(), face) << "mid-flop on open ground: the state holds";
      EXPECT_EQ(*controller.state(), before);
      EXPECT_EQ(controller.faces_entered(), 1u);
    }
  }
}

TEST(FlopRollController, TheGoalIsTurnedIntoTheRobotsFrame) {
  // A robot yawed by 90 degrees sees a goal on the world's +x axis on its own -y axis.
  const double h = std::sqrt(0.5);
  const sim::geometry::Vec3 d = goal_direction_in_model({h, 0.0, 0.0, h}, {1, 2, 0.7}, {11, 2, 5});
  EXPECT_NEAR(d.x, 0.0, 1e-12);
  EXPECT_NEAR(d.y, -10.0, 1e-12);
  EXPECT_NEAR(d.z, 0.0, 1e-12) << "only the horizontal direction counts";
}

TEST(FlopRollDriver, FollowsItsWaypointsAndStopsAtTheLast) {
  const auto model = sim::model::load_model_preset("superball");
  FlopRollDriver driver(distinct_policy(model));
  EXPECT_FALSE(driver.update(on_face(model, 0), 0.0)) << "no route yet";
  driver.set_route({{{{5, 0, 0}, std::nullopt}, {{5, 5, 0}, std::nullopt}}, 0.5});
  FlopRollSensing s = on_face(model, 0);
  EXPECT_TRUE(driver.update(s, 0.0));
  EXPECT_EQ(driver.waypoints_passed(), 0u);
  s.position_m = {4.7, 0.2, 0.7};  // within 0.5 m of the first
  EXPECT_TRUE(driver.update(s, 1.0));
  EXPECT_EQ(driver.waypoints_passed(), 1u);
  EXPECT_FALSE(driver.reached());
  s.position_m = {5.1, 4.8, 0.7};                      // resting on a face within 0.5 m of the last
  s.rest_lengths_m.assign(model.muscles.size(), 0.8);  // the motors' encoders
  const auto hold = driver.update(s, 2.0);
  ASSERT_TRUE(hold);
  EXPECT_EQ(*hold, s.rest_lengths_m) << "it holds its motors where they are";
  EXPECT_FALSE(driver.reached()) << "not before it has settled";
  EXPECT_EQ(driver.update(s, 2.2), hold);
  EXPECT_FALSE(driver.reached());
  EXPECT_EQ(driver.update(s, 2.35), hold) << "still for 0.3 s: settled";
  EXPECT_TRUE(driver.reached());
  EXPECT_EQ(driver.reached_time_s(), 2.35);
  EXPECT_EQ(driver.waypoints_passed(), 2u);
  EXPECT_FALSE(driver.update(s, 2.4)) << "stopped: nothing more";
  driver.set_route({{{{-5, 0, 0}, std::nullopt}}, 0.5});
  EXPECT_FALSE(driver.reached()) << "a new goal starts it again";
  EXPECT_TRUE(driver.update(s, 2.5));
}

TEST(FlopRollDriver, AWaypointOvershotByALittleIsPassed) {
  const auto model = sim::model::load_model_preset("superball");
  FlopRollDriver driver(distinct_policy(model));
  driver.set_route({{{{5, 0, 0}, std::nullopt}, {{5, 5, 0}, std::nullopt}}, 0.5});
  FlopRollSensing s = on_face(model, 0);
  driver.update(s, 0.0);           // the route starts at the origin
  s.position_m = {4.2, 0.9, 0.7};  // 1.2 m short of it, to the side: not yet
  driver.update(s, 1.0);
  EXPECT_EQ(driver.waypoints_passed(), 0u);
  s.position_m = {5.9, -0.6, 0.7};  // 1.1 m away but beyond it along the leg
  driver.update(s, 2.0);
  EXPECT_EQ(driver.waypoints_passed(), 1u);
  driver.set_route({{{{5, 0, 0}, std::nullopt}, {{5, 5, 0}, std::nullopt}}, 0.5});
  driver.update(on_face(model, 0), 3.0);
  s.position_m = {7.0, 0.0, 0.7};  // beyond, but 2 m away: more than three tolerances
  driver.update(s, 4.0);
  EXPECT_EQ(driver.waypoints_passed(), 0u);
}

TEST(FlopRollDriver, WithoutAnApproachItStopsOnTheFirstFaceWithinTheTolerance) {
  const auto model = sim::model::load_model_preset("superball");
  FlopRollDriver driver(distinct_policy(model));
  FlopRollRoute route{{{{5, 0, 0}, std::nullopt}}, 0.5};
  route.approach_radius_m = 0.0;
  driver.set_route(route);
  FlopRollSensing s = on_face(model, 0);
  s.position_m = {4.8, 0.1, 0.7};
  FlopRollSensing mid_flop = s;
  mid_flop.node_in_contact.assign(12, false);
  driver.update(mid_flop, 1.0);
  EXPECT_FALSE(driver.reached()) << "mid-flop it rolls on";
  const auto stop = driver.update(s, 1.1);
  ASSERT_TRUE(stop);
  for (std::size_t m = 0; m < model.muscles.size(); ++m) {
    EXPECT_EQ((*stop)[m], model.muscles[m].rest_length_m) << "no encoders: the rest shape";
  }
  EXPECT_TRUE(driver.reached());
  EXPECT_EQ(driver.reached_time_s(), 1.1);
}

TEST(FlopRollDriver, TimedWaypointsMoveOnWhenTheirTimeIsUp) {
  const auto model = sim::model::load_model_preset("superball");
  FlopRollDriver driver(distinct_policy(model));
  driver.set_route({{{{50, 0, 0}, 20.0}, {{0, 50, 0}, 40.0}, {{-50, 0, 0}, std::nullopt}}, 0.0});
  const FlopRollSensing s = on_face(model, 0);
  driver.update(s, 19.9);
  EXPECT_EQ(driver.waypoints_passed(), 0u);
  driver.update(s, 20.0);
  EXPECT_EQ(driver.waypoints_passed(), 1u);
  driver.update(s, 45.0);
  EXPECT_EQ(driver.waypoints_passed(), 2u);
  driver.update(s, 1e6);
  EXPECT_EQ(driver.waypoints_passed(), 2u) << "the last waypoint has no end";
  EXPECT_FALSE(driver.reached()) << "tolerance 0: never reached";
}

}  // namespace
}  // namespace icosa::coordination::locomotion::flop_roll
