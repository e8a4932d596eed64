// Closest points of two segments: exact cases and a brute-force check.
#include "sim/geometry/segment_closest.hpp"

#include <gtest/gtest.h>

#include <random>

namespace icosa::sim::geometry {
namespace {

TEST(SegmentClosest, CrossingSegmentsMeetAtTheirCrossing) {
  const SegmentClosest c =
      closest_points({-1, 0, 0.1}, {1, 0, 0.1}, {0.5, -1, -0.1}, {0.5, 1, -0.1});
  EXPECT_NEAR(c.s, 0.75, 1e-12);
  EXPECT_NEAR(c.t, 0.5, 1e-12);
  EXPECT_NEAR(c.distance, 0.2, 1e-12);
}

TEST(SegmentClosest, EndsThatFallShortAreClamped) {
  // q lies beyond p's far end, sideways.
  const SegmentClosest c = closest_points({0, 0, 0}, {1, 0, 0}, {2, -1, 0}, {2, 1, 0});
  EXPECT_DOUBLE_EQ(c.s, 1.0);
  EXPECT_NEAR(c.t, 0.5, 1e-12);
  EXPECT_NEAR(c.distance, 1.0, 1e-12);
}

TEST(SegmentClosest, ParallelSegmentsPickTheMiddleOfTheirOverlap) {
  const SegmentClosest c = closest_points({0, 0, 0}, {2, 0, 0}, {1, 0.3, 0}, {3, 0.3, 0});
  EXPECT_NEAR(c.on_p.x, 1.5, 1e-12);
  EXPECT_NEAR(c.on_q.x, 1.5, 1e-12);
  EXPECT_NEAR(c.distance, 0.3, 1e-12);
}

TEST(SegmentClosest, NoPairOfPointsIsCloserThanTheAnswer) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto point = [&] { return Vec3{u(rng), u(rng), u(rng)}; };
  for (int trial = 0; trial < 300; ++trial) {
    const Vec3 p0 = point(), p1 = point(), q0 = point(), q1 = point();
    const SegmentClosest c = closest_points(p0, p1, q0, q1);
    EXPECT_NEAR(norm(c.on_p - c.on_q), c.distance, 1e-12);
    double best = 1e9;
    for (int i = 0; i <= 200; ++i) {
      for (int j = 0; j <= 200; ++j) {
        const Vec3 a = p0 + (i / 200.0) * (p1 - p0), b = q0 + (j / 200.0) * (q1 - q0);
        best = std::min(best, norm(a - b));
      }
    }
    ASSERT_LE(c.distance, best + 1e-12) << "trial " << trial;
    ASSERT_GE(c.distance, best - 0.02) << "trial " << trial;  // the grid's resolution
  }
}

}  // namespace
}  // namespace icosa::sim::geometry
