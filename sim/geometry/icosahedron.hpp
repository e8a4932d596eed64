#pragma once

#include <array>
#include <utility>

namespace icosa::sim::geometry {

struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

inline constexpr int kIcosahedronNodes = 12;
inline constexpr int kIcosahedronRods = 6;
inline constexpr int kIcosahedronCables = 24;

// The 6-strut icosahedron tensegrity (SUPERball) in its symmetric prestressed
// shape, centred at the origin. With strut length L, a = L/2, b = L/4:
//   nodes 0-3 (+-a, 0, +-b) rods along x; 4-7 (+-b, +-a, 0) along y;
//   8-11 (0, +-b, +-a) along z. Rod r joins nodes 2r and 2r+1.
// All 24 cables have length L*sqrt(6)/4. Eight hull faces are equilateral
// cable triangles, the other twelve are isosceles (see ../shared/FACTS.md).
struct IcosahedronGeometry {
  double strut_length_m;
  std::array<Vec3, kIcosahedronNodes> nodes;
  std::array<std::pair<int, int>, kIcosahedronRods> rods;
  std::array<std::pair<int, int>, kIcosahedronCables> cables;
  std::array<std::array<int, 3>, 8> equilateral_faces;
};

IcosahedronGeometry make_icosahedron(double strut_length_m = 1.5);

double distance(const Vec3& a, const Vec3& b);

}  // namespace icosa::sim::geometry
