// Where the sensors sit: each end cap carries two cables, every cable one end cap; the IMU
// frame is orthonormal with x along its rod, outward.
#include "sim/sensors/mounting.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/geometry/vec3_math.hpp"
#include "tests/sim/world/world_fixtures.hpp"

namespace icosa::sim::sensors {
namespace {

using geometry::Vec3;

TEST(CarriedCables, EveryMuscleOnceEveryNodeTwoOfItsOwn) {
  const model::TensegrityModel model = world::testing::superball_preset();
  const auto carried = carried_cables(model);
  ASSERT_EQ(carried.size(), model.nodes.size());
  std::vector<int> times(model.muscles.size(), 0);
  for (std::size_t n = 0; n < carried.size(); ++n) {
    EXPECT_NE(carried[n][0], carried[n][1]) << "node " << n;
    for (const int m : carried[n]) {
      ASSERT_GE(m, 0);
      ASSERT_LT(static_cast<std::size_t>(m), model.muscles.size());
      ++times[static_cast<std::size_t>(m)];
      const auto& muscle = model.muscles[static_cast<std::size_t>(m)];
      EXPECT_TRUE(muscle.node_a == static_cast<int>(n) || muscle.node_b == static_cast<int>(n))
          << "node " << n << " carries muscle " << m << ", which does not touch it";
    }
  }
  for (std::size_t m = 0; m < times.size(); ++m) EXPECT_EQ(times[m], 1) << "muscle " << m;
  EXPECT_EQ(carried_cables(model), carried) << "deterministic";
}

TEST(CarriedCables, RefusesANodeWithoutFourCables) {
  model::TensegrityModel model = world::testing::superball_preset();
  model.muscles.pop_back();
  EXPECT_THROW(carried_cables(model), std::invalid_argument);
}

TEST(ImuMounting, OrthonormalWithXAlongTheRodOutward) {
  const model::TensegrityModel model = world::testing::superball_preset();
  for (const model::RodSpec& rod : model.rods) {
    for (const int node : {rod.node_a, rod.node_b}) {
      const auto q = imu_mounting(model, node);
      EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-12);
      const Vec3 x = geometry::rotate(q, {1, 0, 0}), y = geometry::rotate(q, {0, 1, 0}),
                 z = geometry::rotate(q, {0, 0, 1});
      const int other = node == rod.node_a ? rod.node_b : rod.node_a;
      const Vec3 out = model.nodes[node] - model.nodes[other];
      EXPECT_NEAR(geometry::dot(x, out), geometry::norm(out), 1e-9) << "node " << node;
      EXPECT_NEAR(geometry::dot(x, y), 0.0, 1e-12);
      EXPECT_NEAR(geometry::dot(geometry::cross(x, y), z), 1.0, 1e-12) << "right-handed";
      // y = x cross a with a the model axis least parallel to the rod: y is normal to a.
      const double ax[3] = {std::abs(out.x), std::abs(out.y), std::abs(out.z)};
      const auto least = std::min_element(ax, ax + 3) - ax;
      const double y_along_a[3] = {y.x, y.y, y.z};
      EXPECT_NEAR(y_along_a[least], 0.0, 1e-12) << "node " << node;
    }
  }
}

TEST(ImuMounting, RefusesANodeOnNoRod) {
  model::TensegrityModel model = world::testing::superball_preset();
  model.nodes.push_back({0, 0, 0});
  EXPECT_THROW(imu_mounting(model, static_cast<int>(model.nodes.size()) - 1),
               std::invalid_argument);
}

}  // namespace
}  // namespace icosa::sim::sensors
