#include "coordination/helm/quadrant_state.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <vector>

namespace icosa::coordination::helm {
namespace {

using sim::abstract::AbstractRobot;

double squash(double s, double scale) { return s / (s + scale); }

TEST(QuadrantState, QuadrantsFollowTheHeading) {
  EXPECT_EQ(quadrant_of(0.0, 1.0, 0.2), kFront);
  EXPECT_EQ(quadrant_of(0.0, 0.2, 1.0), kLeft);
  EXPECT_EQ(quadrant_of(0.0, -1.0, 0.5), kBack);
  EXPECT_EQ(quadrant_of(0.0, 0.3, -1.0), kRight);
  // Heading +y: +y is in front, -x is to the left.
  const double up = std::numbers::pi / 2;
  EXPECT_EQ(quadrant_of(up, 0.0, 1.0), kFront);
  EXPECT_EQ(quadrant_of(up, -1.0, 0.0), kLeft);
  EXPECT_EQ(quadrant_of(up, 1.0, 0.1), kRight);
  EXPECT_EQ(quadrant_of(up, 0.1, -1.0), kBack);
}

TEST(QuadrantState, HandMadeScene) {
  const QuadrantStateSpec spec{0.2, 0.1, 1.0};
  const std::vector<AbstractRobot> robots{{25.0, 25.0, 0.0},   // the agent, heading +x
                                          {20.0, 25.0, 0.0},   // behind, 5 m
                                          {25.0, 35.0, 0.0},   // left, 10 m
                                          {25.0, 27.5, 0.0}};  // left, 2.5 m
  const std::vector<domains::Poi> pois{
      {{35.0, 25.0}, 1.0},   // front, 10 m
      {{45.0, 30.0}, 2.0},   // front (20 m ahead, 5 m left), value 2
      {{25.0, 30.0}, 1.0},   // left, 5 m
      {{25.0, 25.5}, 1.0},   // left, 0.5 m: distance clamped to 1 m
      {{26.0, 15.0}, 1.0}};  // right, sqrt(101) m
  const QuadrantState s = quadrant_state(spec, robots, pois, 0);
  const double front = 1.0 / 10.0 + 2.0 / std::hypot(20.0, 5.0);
  const double left = 1.0 / 5.0 + 1.0 / 1.0;
  const double right = 1.0 / std::sqrt(101.0);
  EXPECT_NEAR(s[kFront], squash(front, 0.2), 1e-12);
  EXPECT_NEAR(s[kLeft], squash(left, 0.2), 1e-12);
  EXPECT_EQ(s[kBack], 0.0);
  EXPECT_NEAR(s[kRight], squash(right, 0.2), 1e-12);
  EXPECT_EQ(s[4 + kFront], 0.0);
  EXPECT_NEAR(s[4 + kLeft], squash(1.0 / 10.0 + 1.0 / 2.5, 0.1), 1e-12);
  EXPECT_NEAR(s[4 + kBack], squash(1.0 / 5.0, 0.1), 1e-12);
  EXPECT_EQ(s[4 + kRight], 0.0);
  for (double x : s) {
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, 1.0);
  }
  // Turned around (heading -x): front and back swap, left and right swap.
  std::vector<AbstractRobot> turned = robots;
  turned[0].heading_rad = std::numbers::pi;
  const QuadrantState t = quadrant_state(spec, turned, pois, 0);
  EXPECT_NEAR(t[kBack], s[kFront], 1e-12);
  EXPECT_NEAR(t[kRight], s[kLeft], 1e-12);
  EXPECT_NEAR(t[kLeft], s[kRight], 1e-12);
  EXPECT_NEAR(t[4 + kFront], s[4 + kBack], 1e-12);
}

TEST(QuadrantState, TileCoderIsPerVariable) {
  const learners::TileCoder coder = quadrant_tile_coder();
  EXPECT_EQ(coder.mode(), learners::TilingMode::per_variable);
  EXPECT_EQ(coder.active_count(), 32u);
}

}  // namespace
}  // namespace icosa::coordination::helm
