#include "sim/geometry/icosahedron.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace icosa::sim::geometry {
namespace {

TEST(Icosahedron, EveryCableHasTheSymmetricLength) {
  const auto shape = make_icosahedron(1.5);
  for (const auto& [a, b] : shape.cables) {
    EXPECT_NEAR(distance(shape.nodes[a], shape.nodes[b]), 1.5 * std::sqrt(6.0) / 4.0, 1e-12);
  }
}

TEST(Icosahedron, RodsHaveStrutLengthAndEveryNodeHasFourCables) {
  const auto shape = make_icosahedron(2.0);
  for (const auto& [a, b] : shape.rods)
    EXPECT_NEAR(distance(shape.nodes[a], shape.nodes[b]), 2.0, 1e-12);
  std::array<int, kIcosahedronNodes> degree{};
  std::set<std::pair<int, int>> distinct;
  for (const auto& [a, b] : shape.cables) {
    ++degree[a];
    ++degree[b];
    distinct.insert({std::min(a, b), std::max(a, b)});
  }
  EXPECT_EQ(distinct.size(), 24u);
  for (const int d : degree) EXPECT_EQ(d, 4);
}

TEST(Icosahedron, EquilateralFacesAreCableTriangles) {
  const auto shape = make_icosahedron();
  std::set<std::pair<int, int>> cables;
  for (const auto& [a, b] : shape.cables) cables.insert({std::min(a, b), std::max(a, b)});
  for (const auto& face : shape.equilateral_faces) {
    for (int i = 0; i < 3; ++i) {
      const int a = face[i], b = face[(i + 1) % 3];
      EXPECT_TRUE(cables.count({std::min(a, b), std::max(a, b)})) << a << "-" << b;
    }
  }
}

}  // namespace
}  // namespace icosa::sim::geometry
