#include "coordination/routing/path_planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "sim/world/world_file.hpp"

namespace icosa::coordination::routing {
namespace {

// The mission map: config/worlds/poi_field.yaml's obstacles on its 30 x 30 m field.
std::vector<sim::world::Obstacle> mission_obstacles() {
  return sim::world::world_obstacles(
      sim::world::load_world(ICOSA_SOURCE_DIR "/config/worlds/poi_field.yaml"));
}

// An independent check (not the map's): the least distance from a segment to an obstacle's
// footprint, by dense sampling along the segment with the footprint's own formula.
double sampled_clearance(const sim::world::Obstacle& o, domains::Vec2 a, domains::Vec2 b) {
  const double length = distance(a, b);
  const int samples = std::max(2, static_cast<int>(length / 0.002));
  double least = 1e300;
  for (int k = 0; k <= samples; ++k) {
    const domains::Vec2 p = a + (b - a) * (static_cast<double>(k) / samples);
    double d;
    if (o.shape == sim::world::Obstacle::Shape::cylinder) {
      d = std::hypot(p.x - o.x_m, p.y - o.y_m) - o.radius_m;
    } else {
      const double c = std::cos(o.yaw_rad), s = std::sin(o.yaw_rad);
      const double lx = c * (p.x - o.x_m) + s * (p.y - o.y_m);
      const double ly = -s * (p.x - o.x_m) + c * (p.y - o.y_m);
      const double qx = std::abs(lx) - 0.5 * o.size_x_m, qy = std::abs(ly) - 0.5 * o.size_y_m;
      d = std::hypot(std::max(qx, 0.0), std::max(qy, 0.0)) + std::min(std::max(qx, qy), 0.0);
    }
    least = std::min(least, d);
  }
  return least;
}

TEST(PathPlanner, PathsOnTheMissionMapNeverCrossAnInflatedObstacleOverManySeeds) {
  const ObstacleMap map({0, 0, 30, 30}, mission_obstacles(), 1.2);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coordinate(0.0, 30.0);
  int planned = 0, detours = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    domains::Vec2 start, goal;
    do start = {coordinate(rng), coordinate(rng)};
    while (!map.point_free(start));
    do goal = {coordinate(rng), coordinate(rng)};
    while (!map.point_free(goal));
    for (const PlannerKind kind : {PlannerKind::rrt_connect, PlannerKind::rrt_star}) {
      PlannerSettings settings;
      settings.kind = kind;
      settings.time_budget_s = kind == PlannerKind::rrt_star ? 0.05 : 1.0;
      const PlanResult result = plan_path(map, start, goal, settings, seed);
      ASSERT_EQ(result.status, PlanStatus::found) << "seed " << seed;
      ++planned;
      detours += result.waypoints.size() > 2 ? 1 : 0;
      EXPECT_EQ(result.waypoints.front(), start);
      EXPECT_EQ(result.waypoints.back(), goal);
      EXPECT_NEAR(result.length_m, path_length(result.waypoints), 1e-9);
      EXPECT_GE(result.length_m, distance(start, goal) - 1e-9);
      for (std::size_t i = 1; i < result.waypoints.size(); ++i) {
        const domains::Vec2 a = result.waypoints[i - 1], b = result.waypoints[i];
        for (const sim::world::Obstacle& o : map.obstacles()) {
          EXPECT_GT(sampled_clearance(o, a, b), 1.2 - 1e-3)
              << "seed " << seed << " segment " << i << " of " << planner_kind_name(kind);
        }
        for (const domains::Vec2 p : {a, b}) {
          EXPECT_TRUE(p.x >= 0 && p.x <= 30 && p.y >= 0 && p.y <= 30);
        }
      }
    }
  }
  EXPECT_EQ(planned, 120);
  EXPECT_GT(detours, 20);  // the map makes many queries go around something
}

TEST(PathPlanner, ShortcutKeepsOnlyWaypointsTheObstacleNeeds) {
  // A wall from y = 0 to y = 8 at x = 10: from (5, 2) to (15, 2) the path goes over its end.
  const ObstacleMap map({0, 0, 20, 20}, {sim::world::Obstacle::box(10, 4, 0.5, 8, 1)}, 0.5);
  const PlanResult result = plan_path(map, {5, 2}, {15, 2}, PlannerSettings{}, 3);
  ASSERT_EQ(result.status, PlanStatus::found);
  ASSERT_GE(result.waypoints.size(), 3u);
  // Every waypoint but the ends is needed: skipping it would cross the inflated wall.
  for (std::size_t i = 1; i + 1 < result.waypoints.size(); ++i) {
    EXPECT_FALSE(map.segment_free(result.waypoints[i - 1], result.waypoints[i + 1]));
  }
  // The shortest path bends once at the inflated wall end (about 16.4 m); RRTConnect's first
  // path, shortcut and pulled taut, comes within 15 % of it.
  EXPECT_LT(result.length_m, 1.15 * 2 * std::hypot(5.0, 6.5));
}

TEST(PathPlanner, TheSameQuerySeedPlansTheSamePath) {
  const ObstacleMap map({0, 0, 30, 30}, mission_obstacles(), 1.2);
  const PlanResult a = plan_path(map, {15, 15}, {15, 3}, PlannerSettings{}, 42);
  const PlanResult b = plan_path(map, {15, 15}, {15, 3}, PlannerSettings{}, 42);
  ASSERT_EQ(a.status, PlanStatus::found);
  ASSERT_GT(a.waypoints.size(), 2u);  // the wall at y = 8 is in the way
  ASSERT_EQ(a.waypoints.size(), b.waypoints.size());
  for (std::size_t i = 0; i < a.waypoints.size(); ++i) EXPECT_EQ(a.waypoints[i], b.waypoints[i]);
}

TEST(PathPlanner, AGoalWalledInHasNoPathAndBlockedEndsAreNamed) {
  // A closed ring of four walls around (10, 10).
  const ObstacleMap map(
      {0, 0, 20, 20},
      {sim::world::Obstacle::box(10, 13, 7, 0.5, 1), sim::world::Obstacle::box(10, 7, 7, 0.5, 1),
       sim::world::Obstacle::box(7, 10, 0.5, 7, 1), sim::world::Obstacle::box(13, 10, 0.5, 7, 1)},
      0.5);
  PlannerSettings settings;
  settings.time_budget_s = 0.2;
  EXPECT_EQ(plan_path(map, {2, 2}, {10, 10}, settings, 1).status, PlanStatus::no_path);
  settings.kind = PlannerKind::prm_star;
  EXPECT_EQ(plan_path(map, {2, 2}, {10, 10}, settings, 1).status, PlanStatus::no_path);
  EXPECT_EQ(plan_path(map, {10, 13}, {2, 2}, settings, 1).status, PlanStatus::start_blocked);
  EXPECT_EQ(plan_path(map, {2, 2}, {7, 10}, settings, 1).status, PlanStatus::goal_blocked);
}

TEST(PathPlanner, RrtStarStopsAtTheCostThreshold) {
  const ObstacleMap map({0, 0, 30, 30}, mission_obstacles(), 1.2);
  PlannerSettings settings;
  settings.kind = PlannerKind::rrt_star;
  settings.time_budget_s = 5.0;
  settings.cost_threshold_m = 100.0;  // any path will do: it stops at the first one
  const PlanResult quick = plan_path(map, {15, 15}, {15, 3}, settings, 7);
  ASSERT_EQ(quick.status, PlanStatus::found);
  EXPECT_LT(quick.planning_time_s, 2.5);
  EXPECT_THROW(parse_planner_kind("a_star"), std::invalid_argument);
  EXPECT_EQ(parse_planner_kind("prm_star"), PlannerKind::prm_star);
}

}  // namespace
}  // namespace icosa::coordination::routing
