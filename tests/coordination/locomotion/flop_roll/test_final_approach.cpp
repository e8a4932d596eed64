// The final approach: the rigid hull's landing after each flop its base allows, the flop that
// starts the sequence ending nearest the goal, and the approach run instant by instant (flop
// on landing, hold within the tolerance, arrive once settled, approach again if it settled
// outside).
#include "coordination/locomotion/flop_roll/final_approach.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "coordination/locomotion/flop_roll/flop_state.hpp"
#include "sim/geometry/quaternion.hpp"
#include "sim/geometry/vec3_math.hpp"
#include "sim/world/placement.hpp"
#include "tests/coordination/locomotion/flop_roll/distinct_policy.hpp"

namespace icosa::coordination::locomotion::flop_roll {
namespace {

using sim::geometry::Vec3;

// The rigid hull resting on `face` at the origin: the face down, its plane at z = 0.
HullPose resting_on(const sim::model::TensegrityModel& model, int face) {
  HullPose pose;
  pose.orientation =
      sim::geometry::rotation_between(hull_face_normal(model, face), Vec3{0.0, 0.0, -1.0});
  double lowest = 0.0;
  for (const auto& node : model.nodes) {
    lowest = std::min(lowest, sim::geometry::rotate(pose.orientation, node).z);
  }
  pose.centre_m = {0.0, 0.0, -lowest};
  return pose;
}

Vec3 node_at(const sim::model::TensegrityModel& model, const HullPose& pose, int n) {
  return pose.centre_m + sim::geometry::rotate(pose.orientation, model.nodes[n]);
}

TEST(FlopLandings, TheHullTipsOverTheSideOntoTheFaceAcrossIt) {
  const auto model = sim::model::load_model_preset("superball");
  for (std::size_t face = 0; face < model.hull_faces.size(); ++face) {
    const HullPose pose = resting_on(model, static_cast<int>(face));
    const auto landings = flop_landings(model, static_cast<int>(face), pose);
    EXPECT_EQ(landings.size(), model.hull_faces[face].muscle_edges == 3 ? 3u : 2u)
        << "every side of an equilateral face, the two muscle sides of an isosceles one";
    for (const FlopLanding& l : landings) {
      const auto& next = model.hull_faces[l.face].nodes;
      EXPECT_NE(l.face, static_cast<int>(face));
      for (const int shared : {l.state[0], l.state[1]}) {
        EXPECT_NE(std::find(next.begin(), next.end(), shared), next.end()) << "the side's nodes";
        EXPECT_LT(distance(node_at(model, l.pose, shared), node_at(model, pose, shared)), 1e-9)
            << "the side is the hinge: its nodes stay";
      }
      for (const int n : next) EXPECT_NEAR(node_at(model, l.pose, n).z, 0.0, 1e-9) << "lies flat";
      for (std::size_t n = 0; n < model.nodes.size(); ++n) {
        EXPECT_GT(node_at(model, l.pose, static_cast<int>(n)).z, -1e-9) << "above the ground";
      }
      // The landing lies beyond the side, away from the old face's third node.
      const Vec3 over = l.pose.centre_m - pose.centre_m;
      const Vec3 toward_third = node_at(model, pose, l.state[2]) - pose.centre_m;
      EXPECT_LT(over.x * toward_third.x + over.y * toward_third.y, 0.0);
      EXPECT_GT(std::hypot(over.x, over.y), 0.3) << "a flop moves the centre by a face";
    }
  }
}

TEST(ApproachFlop, StartsTheShortestSequenceThatEndsOnTheGoal) {
  const auto model = sim::model::load_model_preset("superball");
  const int face = static_cast<int>(sim::world::first_equilateral_face(model));
  const HullPose pose = resting_on(model, face);
  const auto first = flop_landings(model, face, pose);
  const FlopLanding& one = first[1];
  const FlopLanding two = flop_landings(model, one.face, one.pose)[0];
  const ApproachChoice to_two = approach_flop(model, face, pose, two.pose.centre_m, 0.05);
  EXPECT_EQ(to_two.state, one.state);
  EXPECT_EQ(to_two.flops, 2);
  EXPECT_LT(to_two.predicted_distance_m, 1e-9);
  // A goal at the first landing is one flop, even with later ones that pass near it again.
  const ApproachChoice to_one = approach_flop(model, face, pose, first[2].pose.centre_m, 0.3);
  EXPECT_EQ(to_one.state, first[2].state);
  EXPECT_EQ(to_one.flops, 1);
  EXPECT_THROW(approach_flop(model, face, pose, {}, 0.1, 0), std::invalid_argument);
}

// What the robot at `pose` on `face` senses (or mid-flop: no contacts), its encoders at 0.85 m.
FlopRollSensing sensed(const sim::model::TensegrityModel& model, int face, const HullPose& pose,
                       bool resting = true) {
  FlopRollSensing s;
  s.node_in_contact.assign(model.nodes.size(), false);
  if (resting) {
    for (const int n : model.hull_faces[face].nodes) s.node_in_contact[n] = true;
  }
  s.orientation = pose.orientation;
  s.position_m = pose.centre_m;
  s.rest_lengths_m.assign(model.muscles.size(), 0.85);
  return s;
}

TEST(FinalApproach, FlopsOnEachLandingHoldsWithinTheToleranceAndArrivesOnceSettled) {
  const auto model = sim::model::load_model_preset("superball");
  const auto policy = distinct_policy(model);
  const int face = static_cast<int>(sim::world::first_equilateral_face(model));
  const HullPose pose = resting_on(model, face);
  const auto landings = flop_landings(model, face, pose);
  // The goal two flops away: the second landing farthest from the start.
  Vec3 goal;
  for (const FlopLanding& second : flop_landings(model, landings[0].face, landings[0].pose)) {
    if (norm(second.pose.centre_m - pose.centre_m) > norm(goal - pose.centre_m)) {
      goal = second.pose.centre_m;
    }
  }
  goal.z = 0.0;
  FinalApproach approach(policy);
  EXPECT_FALSE(approach.update(sensed(model, face, pose, false), -1, 0.0, goal, 0.2))
      << "mid-flop before its first landing: the flop under way goes on";
  const auto flop = approach.update(sensed(model, face, pose), face, 0.1, goal, 0.2);
  ASSERT_TRUE(flop);
  EXPECT_EQ(*flop, policy->targets(approach_flop(model, face, pose, goal, 0.2).state));
  EXPECT_EQ(approach.flops(), 1u);
  // Lands on the planned face, then near the goal.
  const auto again = approach.update(sensed(model, landings[0].face, landings[0].pose),
                                     landings[0].face, 1.0, goal, 0.2);
  EXPECT_EQ(approach.flops(), 2u);
  ASSERT_TRUE(again);
  HullPose near_goal = pose;
  near_goal.centre_m = {goal.x + 0.1, goal.y, pose.centre_m.z};
  const auto hold = approach.update(sensed(model, face, near_goal), face, 2.0, goal, 0.2);
  ASSERT_TRUE(hold);
  EXPECT_EQ(*hold, std::vector<double>(24, 0.85)) << "holds its motors where they are";
  EXPECT_TRUE(approach.holding());
  EXPECT_FALSE(approach.arrived());
  approach.update(sensed(model, face, near_goal), face, 2.2, goal, 0.2);
  EXPECT_FALSE(approach.arrived());
  approach.update(sensed(model, face, near_goal), face, 2.31, goal, 0.2);
  EXPECT_TRUE(approach.arrived()) << "still for 0.3 s within the tolerance";
}

TEST(FinalApproach, SettledOutsideTheToleranceItApproachesAgain) {
  const auto model = sim::model::load_model_preset("superball");
  const auto policy = distinct_policy(model);
  const int face = static_cast<int>(sim::world::first_equilateral_face(model));
  const HullPose pose = resting_on(model, face);
  const Vec3 goal{1.0, 0.0, 0.0};
  FinalApproach approach(policy);
  HullPose inside = pose;
  inside.centre_m = {0.95, 0.0, pose.centre_m.z};
  approach.update(sensed(model, face, inside), face, 0.0, goal, 0.2);  // lands within: holds
  ASSERT_TRUE(approach.holding());
  // It rocks off to 0.5 m away while it settles, and stays there.
  HullPose outside = pose;
  outside.centre_m = {0.5, 0.0, pose.centre_m.z};
  approach.update(sensed(model, face, outside), face, 0.5, goal, 0.2);
  EXPECT_TRUE(approach.holding());
  const auto replanned = approach.update(sensed(model, face, outside), face, 0.9, goal, 0.2);
  EXPECT_FALSE(approach.holding());
  EXPECT_FALSE(approach.arrived());
  ASSERT_TRUE(replanned);
  EXPECT_EQ(*replanned, policy->targets(approach_flop(model, face, outside, goal, 0.2).state));
}

}  // namespace
}  // namespace icosa::coordination::locomotion::flop_roll
