#include "coordination/routing/obstacle_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace icosa::coordination::routing {
namespace {

constexpr double kPi = std::numbers::pi;

ObstacleMap one_box(double yaw_rad = 0.0, double inflation = 0.5) {
  return ObstacleMap({0, 0, 20, 20}, {sim::world::Obstacle::box(10, 10, 4, 2, 1, yaw_rad)},
                     inflation);
}

TEST(ObstacleMap, BoxFootprintDistanceIsExactOnEachSideAndCorner) {
  const ObstacleMap map = one_box();
  EXPECT_DOUBLE_EQ(map.footprint_distance(0, {13, 10}), 1.0);    // 1 m right of the +x face
  EXPECT_DOUBLE_EQ(map.footprint_distance(0, {10, 12.5}), 1.5);  // above the +y face
  EXPECT_DOUBLE_EQ(map.footprint_distance(0, {15, 15}), 5.0);    // corner (12, 11): 3-4-5
  EXPECT_DOUBLE_EQ(map.footprint_distance(0, {10, 10}), -1.0);   // centre: 1 m inside
}

TEST(ObstacleMap, YawTurnsTheFootprint) {
  const ObstacleMap turned = one_box(kPi / 2);  // now 2 wide in x, 4 tall in y
  EXPECT_NEAR(turned.footprint_distance(0, {10, 13}), 1.0, 1e-12);
  EXPECT_NEAR(turned.footprint_distance(0, {12, 10}), 1.0, 1e-12);
}

TEST(ObstacleMap, CylinderAndInflation) {
  const ObstacleMap map({0, 0, 20, 20}, {sim::world::Obstacle::cylinder(5, 5, 1, 1)}, 0.5);
  EXPECT_DOUBLE_EQ(map.footprint_distance(0, {8, 5}), 2.0);
  EXPECT_DOUBLE_EQ(map.clearance({8, 5}), 1.5);
  EXPECT_TRUE(map.point_free({6.6, 5}));
  EXPECT_FALSE(map.point_free({6.4, 5}));  // inside radius + inflation (1.5)
}

TEST(ObstacleMap, PointsOutsideTheFieldAreNotFree) {
  const ObstacleMap map({0, 0, 20, 20}, {}, 0.5);
  EXPECT_TRUE(map.point_free({0, 0}));
  EXPECT_FALSE(map.point_free({-0.01, 5}));
  EXPECT_FALSE(map.segment_free({1, 1}, {21, 1}));
}

TEST(ObstacleMap, SegmentPassingBetweenSamplesIsStillBlocked) {
  // A thin wall crossed at a shallow angle: both ends free, the middle blocked.
  const ObstacleMap map({0, 0, 20, 20}, {sim::world::Obstacle::box(10, 10, 0.05, 6, 1)}, 0.0);
  EXPECT_TRUE(map.point_free({5, 10}));
  EXPECT_TRUE(map.point_free({15, 10.2}));
  EXPECT_FALSE(map.segment_free({5, 10}, {15, 10.2}));
  EXPECT_TRUE(map.segment_free({5, 14}, {15, 14}));  // passes above the wall's end (y 13)
}

TEST(ObstacleMap, SegmentGrazingTheInflatedCornerIsDecidedByTheCornerDistance) {
  const ObstacleMap map = one_box(0.0, 1.0);  // corner (12, 11), inflated by 1
  // A horizontal segment 0.9 m above the top face: within the inflation.
  EXPECT_FALSE(map.segment_free({5, 11.9}, {15, 11.9}));
  EXPECT_TRUE(map.segment_free({5, 12.1}, {15, 12.1}));
  // A diagonal past the corner: its closest approach to (12, 11) decides.
  const domains::Vec2 a{11.0, 14.0}, b{15.0, 10.0};  // line x + y = 25: distance to corner 2/sqrt2
  EXPECT_NEAR(point_segment_distance({12, 11}, a, b), std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(map.segment_free(a, b));
  const ObstacleMap fatter = one_box(0.0, 1.5);
  EXPECT_FALSE(fatter.segment_free(a, b));
}

TEST(ObstacleMap, NearestFreeMovesAPointOutOfTheInflation) {
  const ObstacleMap map({0, 0, 20, 20}, {sim::world::Obstacle::cylinder(5, 5, 1, 1)}, 0.5);
  const auto moved = map.nearest_free({6.25, 5}, 2.0);
  ASSERT_TRUE(moved);
  EXPECT_TRUE(map.point_free(*moved));
  EXPECT_NEAR(distance(*moved, {5, 5}), 1.55, 1e-9);  // the first ring (0.3 m) that clears 1.5
  EXPECT_FALSE(map.nearest_free({5, 5}, 1.0));        // nothing free within 1 m of the centre
  EXPECT_THROW(ObstacleMap({0, 0, 0, 20}, {}, 0.5), std::invalid_argument);
}

// Issue 22: the radius may come from another program (a poi_set's observation_radius_m):
// the search is cut to the field's reach and to a budget of points, whatever the numbers.
TEST(ObstacleMap, NearestFreeIsBoundedWhateverTheRadius) {
  // One box covering all of the field but a rim of 0.5 m: the search must go wide.
  const ObstacleMap map({0, 0, 30, 30}, {sim::world::Obstacle::box(15, 15, 29, 29, 1)}, 0.0);
  EXPECT_FALSE(map.nearest_free({15, 15}, 1.0)) << "nothing free within 1 m";
  const auto found = map.nearest_free({15, 15}, 1e9);  // cut to the field's farthest corner
  ASSERT_TRUE(found);
  EXPECT_TRUE(map.point_free(*found));
  EXPECT_GT(distance(*found, {15, 15}), 14.5);
  EXPECT_LT(distance(*found, {15, 15}), 14.5 + 0.1 + 1e-9) << "still the first ring of 0.1 m";
  EXPECT_TRUE(map.nearest_free({15, 15}, HUGE_VAL));
  // Far outside the field: some 1e300 rings of 0.1 m before; now a budget of points.
  EXPECT_FALSE(map.nearest_free({1e300, 1e300}, 1e308));
  if (const auto far = map.nearest_free({-5e4, 15}, 1e6)) {
    EXPECT_TRUE(map.point_free(*far)) << "whatever it finds is free";
  }
  EXPECT_FALSE(map.nearest_free({std::nan(""), 15}, 10.0));
  EXPECT_FALSE(map.nearest_free({15, 15}, std::nan("")));
  EXPECT_THROW(map.nearest_free({15, 15}, 1.0, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace icosa::coordination::routing
