// The cross-track error of a followed path: the distance of each position from the nearest leg.
#include "coordination/locomotion/flop_roll/cross_track.hpp"

#include <gtest/gtest.h>

namespace icosa::coordination::locomotion::flop_roll {
namespace {

TEST(CrossTrack, DistancesFromTheNearestLegOfThePath) {
  const std::vector<sim::geometry::Vec3> path{{0, 0, 0}, {10, 0, 0}, {10, 10, 0}};
  EXPECT_DOUBLE_EQ(distance_from_polyline(path, {5, 2, 7}), 2.0) << "beside the first leg, z aside";
  EXPECT_DOUBLE_EQ(distance_from_polyline(path, {12, 5, 0}), 2.0) << "beside the second";
  EXPECT_DOUBLE_EQ(distance_from_polyline(path, {-3, 4, 0}), 5.0) << "before the start: its end";
  EXPECT_DOUBLE_EQ(distance_from_polyline({{1, 1, 0}}, {4, 5, 0}), 5.0) << "a single point";
  const CrossTrack track = cross_track(path, {{5, 2, 0}, {12, 5, 0}, {10, 10, 0}, {9, 1, 0}});
  EXPECT_EQ(track.samples, 4u);
  EXPECT_DOUBLE_EQ(track.max_m, 2.0);
  EXPECT_DOUBLE_EQ(track.mean_m, (2.0 + 2.0 + 0.0 + 1.0) / 4.0);
  EXPECT_THROW(distance_from_polyline({}, {0, 0, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace icosa::coordination::locomotion::flop_roll
