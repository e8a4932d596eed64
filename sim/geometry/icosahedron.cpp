#include "sim/geometry/icosahedron.hpp"

#include <cmath>

namespace icosa::sim::geometry {

IcosahedronGeometry make_icosahedron(double strut_length_m) {
  const double a = strut_length_m / 2.0;
  const double b = strut_length_m / 4.0;
  return IcosahedronGeometry{
      strut_length_m,
      {{{-a, 0, b},
        {a, 0, b},
        {-a, 0, -b},
        {a, 0, -b},
        {b, -a, 0},
        {b, a, 0},
        {-b, -a, 0},
        {-b, a, 0},
        {0, b, -a},
        {0, b, a},
        {0, -b, -a},
        {0, -b, a}}},
      {{{0, 1}, {2, 3}, {4, 5}, {6, 7}, {8, 9}, {10, 11}}},
      {{{0, 6},  {0, 7},  {0, 9}, {0, 11}, {1, 4},  {1, 5},  {1, 9}, {1, 11},
        {2, 6},  {2, 7},  {2, 8}, {2, 10}, {3, 4},  {3, 5},  {3, 8}, {3, 10},
        {4, 10}, {4, 11}, {5, 8}, {5, 9},  {6, 10}, {6, 11}, {7, 8}, {7, 9}}},
      {{{0, 6, 11},
        {0, 7, 9},
        {1, 4, 11},
        {1, 5, 9},
        {2, 6, 10},
        {2, 7, 8},
        {3, 4, 10},
        {3, 5, 8}}},
  };
}

double distance(const Vec3& a, const Vec3& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                   (a.z - b.z) * (a.z - b.z));
}

}  // namespace icosa::sim::geometry
