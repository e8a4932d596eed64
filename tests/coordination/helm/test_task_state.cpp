#include "coordination/helm/task_state.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace icosa::coordination::helm {
namespace {

using sim::abstract::AbstractRobot;
constexpr double kPi = std::numbers::pi;

TEST(TaskState, HandMadeScene) {
  const TaskStateSpec spec{100.0, 10.0, 4.0};
  // Robot 0 at (10, 10) heading +x; the POI 10 m straight to its left.
  const std::vector<AbstractRobot> robots{{10.0, 10.0, 0.0},   // the agent
                                          {10.0, 22.0, 1.0},   // 2 m from the POI: counts
                                          {30.0, 30.0, 0.0},   // far: does not count
                                          {19.0, 20.0, 0.0},   // 9 m: counts
                                          {10.0, 30.5, 0.0}};  // 10.5 m: does not count
  const std::vector<domains::Poi> pois{{{10.0, 20.0}, 1.0}, {{0.0, 10.0}, 1.0}};
  const TaskState s = task_state(spec, robots, pois, 0, 0);
  EXPECT_NEAR(s[0], kPi / 2, 1e-6);
  EXPECT_NEAR(s[1], std::sqrt(10.0 / 100.0), 1e-12);
  EXPECT_EQ(s[2], 2.0);
  // The POI right behind: angle pi; 10 m away; nobody else around it.
  const TaskState behind = task_state(spec, robots, pois, 0, 1);
  EXPECT_NEAR(std::abs(behind[0]), kPi, 1e-6);
  EXPECT_EQ(behind[2], 0.0);
  // Seen from robot 1 (2 m above the POI heading 1 rad): the agent itself is not counted,
  // robot 3 is; the POI is at -pi/2 - 1 from its heading.
  const TaskState from1 = task_state(spec, robots, pois, 1, 0);
  EXPECT_NEAR(from1[0], -kPi / 2 - 1.0, 1e-6);
  EXPECT_NEAR(from1[1], std::sqrt(2.0 / 100.0), 1e-12);
  EXPECT_EQ(from1[2], 1.0);
}

TEST(TaskState, AngleIsPositiveToTheLeftForAnyHeading) {
  const TaskStateSpec spec{100.0, 10.0, 4.0};
  for (double heading = -3.0; heading <= 3.0; heading += 0.25) {
    // A POI 5 m away, 0.3 rad to the left of the heading.
    const AbstractRobot r{50.0, 50.0, heading};
    const domains::Vec2 poi{50.0 + 5.0 * std::cos(heading + 0.3),
                            50.0 + 5.0 * std::sin(heading + 0.3)};
    const TaskState s = task_state(spec, r, poi, 0);
    EXPECT_NEAR(s[0], 0.3, 1e-6) << heading;
    EXPECT_NEAR(s[1], std::sqrt(0.05), 1e-12);
  }
}

TEST(TaskState, FastAtan2MatchesStdAtan2) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double y = u(rng), x = u(rng);
    worst = std::max(worst, std::abs(fast_atan2(y, x) - std::atan2(y, x)));
  }
  EXPECT_LT(worst, 1e-6);
  // Axes and the octant boundaries exactly.
  EXPECT_EQ(fast_atan2(0.0, 0.0), 0.0);
  EXPECT_NEAR(fast_atan2(0.0, -1.0), kPi, 1e-12);
  EXPECT_NEAR(fast_atan2(1.0, 0.0), kPi / 2, 1e-12);
  EXPECT_NEAR(fast_atan2(-1.0, 0.0), -kPi / 2, 1e-12);
  EXPECT_NEAR(fast_atan2(1.0, 1.0), kPi / 4, 1e-12);
  EXPECT_NEAR(fast_atan2(-1.0, -1.0), -3 * kPi / 4, 1e-12);
}

TEST(TaskState, DistanceAndDensityAreClamped) {
  const TaskStateSpec spec{50.0, 10.0, 4.0};
  const TaskState s = task_state(spec, AbstractRobot{0.0, 0.0, 0.0}, domains::Vec2{80.0, 0.0}, 9);
  EXPECT_EQ(s[1], 1.0);
  EXPECT_EQ(s[2], 4.0);
  // On the POI: angle 0 by convention, distance 0.
  const TaskState on = task_state(spec, AbstractRobot{3.0, 4.0, 2.0}, domains::Vec2{3.0, 4.0}, 0);
  EXPECT_EQ(on[0], 0.0);
  EXPECT_EQ(on[1], 0.0);
}

TEST(TaskState, TileCoderIsJointOverThreeVariables) {
  const learners::TileCoder coder = task_tile_coder(TaskStateSpec{});
  EXPECT_EQ(coder.mode(), learners::TilingMode::joint);
  EXPECT_EQ(coder.variable_count(), 3u);
  EXPECT_EQ(coder.active_count(), 4u);
  EXPECT_EQ(coder.feature_count(), 4u * 12 * 12 * 12);
}

}  // namespace
}  // namespace icosa::coordination::helm
