#include "coordination/routing/route_tracker.hpp"

#include <gtest/gtest.h>

namespace icosa::coordination::routing {
namespace {

RouteTracker l_shaped() {
  RouteTracker tracker;  // waypoint tolerance 1.5, goal 1.0, stray 3, no progress 30 s
  tracker.set_path({{0, 0}, {10, 0}, {10, 10}}, 0.0);
  return tracker;
}

TEST(RouteTracker, AdvancesWithinTheWaypointToleranceAndFinishesAtTheGoal) {
  RouteTracker tracker = l_shaped();
  EXPECT_EQ(tracker.current_index(), 1u);
  EXPECT_EQ(tracker.update({5, 0}, 5), RouteEvent::none);
  EXPECT_EQ(tracker.update({8.6, 0}, 8), RouteEvent::advanced);  // 1.4 m from (10, 0)
  EXPECT_EQ(tracker.current_goal(), (domains::Vec2{10, 10}));
  EXPECT_TRUE(tracker.at_last());
  EXPECT_EQ(tracker.update({10, 8.6}, 18), RouteEvent::none);  // the goal needs 1.0 m
  EXPECT_EQ(tracker.update({10, 9.1}, 19), RouteEvent::finished);
  EXPECT_TRUE(tracker.finished());
  EXPECT_EQ(tracker.update({0, 0}, 20), RouteEvent::none);  // nothing after finishing
}

TEST(RouteTracker, StrayingFromTheCurrentSegmentAsksForAReplan) {
  RouteTracker tracker = l_shaped();
  EXPECT_EQ(tracker.update({5, 2.9}, 3), RouteEvent::none);
  EXPECT_EQ(tracker.update({5, 3.1}, 4), RouteEvent::strayed);
}

TEST(RouteTracker, NoProgressForTheStatedTimeIsAStall) {
  RouteTracker tracker = l_shaped();
  // Rocking in place 10 m from the waypoint: no metre of progress.
  EXPECT_EQ(tracker.update({0.5, 0}, 10), RouteEvent::none);
  EXPECT_EQ(tracker.update({0.2, 0}, 29.9), RouteEvent::none);
  EXPECT_EQ(tracker.update({0.4, 0}, 30.0), RouteEvent::stalled);
  EXPECT_EQ(tracker.update({0.4, 0}, 31.0),
            RouteEvent::none);  // one report, then the clock restarts
  // Progress resets the clock.
  EXPECT_EQ(tracker.update({2.0, 0}, 50), RouteEvent::none);
  EXPECT_EQ(tracker.update({2.1, 0}, 79), RouteEvent::none);
  EXPECT_EQ(tracker.update({2.1, 0}, 80), RouteEvent::stalled);
}

}  // namespace
}  // namespace icosa::coordination::routing
