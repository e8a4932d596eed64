#include "sim/world/body_orientation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "sim/geometry/icosahedron.hpp"
#include "sim/geometry/vec3_math.hpp"

namespace icosa::sim::world {
namespace {

using Quaternion = std::array<double, 4>;

using geometry::rotate;

Quaternion random_unit_quaternion(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  Quaternion q{normal(rng), normal(rng), normal(rng), normal(rng)};
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const double sign = q[0] < 0 ? -1.0 : 1.0;
  for (double& c : q) c *= sign / n;
  return q;
}

std::vector<geometry::Vec3> placed(const std::vector<geometry::Vec3>& nodes, const Quaternion& q,
                                   const geometry::Vec3& shift) {
  std::vector<geometry::Vec3> out;
  for (const geometry::Vec3& p : nodes) {
    const geometry::Vec3 r = rotate(q, p);
    out.push_back({r.x + shift.x, r.y + shift.y, r.z + shift.z});
  }
  return out;
}

std::vector<geometry::Vec3> model_nodes() {
  const auto icosahedron = geometry::make_icosahedron(1.5);
  return {icosahedron.nodes.begin(), icosahedron.nodes.end()};
}

TEST(BodyOrientation, RecoversAnyRotationOfTheUndeformedRobot) {
  const std::vector<geometry::Vec3> model = model_nodes();
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const Quaternion truth = random_unit_quaternion(rng);
    const auto world = placed(model, truth, {3.0, -2.0, 0.7});
    const Quaternion q = best_fit_orientation(model, world);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(q[i], truth[i], 1e-9) << "trial " << trial;
  }
}

TEST(BodyOrientation, IdentityWhenNothingTurned) {
  const std::vector<geometry::Vec3> model = model_nodes();
  const Quaternion q = best_fit_orientation(model, placed(model, {1, 0, 0, 0}, {0, 0, 5}));
  EXPECT_NEAR(q[0], 1.0, 1e-12);
  EXPECT_NEAR(std::abs(q[1]) + std::abs(q[2]) + std::abs(q[3]), 0.0, 1e-12);
}

// A deformed robot: node noise of 1 cm moves the fit by well under a degree.
TEST(BodyOrientation, ADeformedRobotGivesTheNearestRigidTurn) {
  const std::vector<geometry::Vec3> model = model_nodes();
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.01);
  for (int trial = 0; trial < 50; ++trial) {
    const Quaternion truth = random_unit_quaternion(rng);
    auto world = placed(model, truth, {0, 0, 1});
    for (geometry::Vec3& p : world) {
      p.x += noise(rng);
      p.y += noise(rng);
      p.z += noise(rng);
    }
    const Quaternion q = best_fit_orientation(model, world);
    const double dot = q[0] * truth[0] + q[1] * truth[1] + q[2] * truth[2] + q[3] * truth[3];
    const double angle = 2.0 * std::acos(std::min(1.0, std::abs(dot)));
    EXPECT_LT(angle, 1.0 * M_PI / 180.0) << "trial " << trial;
  }
}

TEST(BodyOrientation, MismatchedNodeCountsAreAnError) {
  const std::vector<geometry::Vec3> model = model_nodes();
  const std::vector<geometry::Vec3> fewer(model.begin(), model.begin() + 5);
  EXPECT_THROW(best_fit_orientation(model, fewer), std::invalid_argument);
}

}  // namespace
}  // namespace icosa::sim::world
