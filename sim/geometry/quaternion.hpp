#pragma once

#include <array>
#include <cmath>

#include "sim/geometry/icosahedron.hpp"

// Unit quaternions (w, x, y, z) as plain arrays, the few operations placements and the flop
// predictions need. Kept C++17-clean like vec3_math.hpp.
namespace icosa::sim::geometry {

using Quaternion = std::array<double, 4>;

// a then b is multiply(b, a): the product a b.
inline Quaternion multiply(const Quaternion& a, const Quaternion& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

// The shortest rotation taking unit vector `from` to unit vector `to`.
inline Quaternion rotation_between(const Vec3& from, const Vec3& to) {
  const double dot = from.x * to.x + from.y * to.y + from.z * to.z;
  if (dot < -1.0 + 1e-12) {  // opposite: half a turn about any perpendicular axis
    const Vec3 axis =
        std::abs(from.x) < 0.9 ? Vec3{0.0, -from.z, from.y} : Vec3{-from.z, 0.0, from.x};
    const double n = std::sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z);
    return {0.0, axis.x / n, axis.y / n, axis.z / n};
  }
  Quaternion q{1.0 + dot, from.y * to.z - from.z * to.y, from.z * to.x - from.x * to.z,
               from.x * to.y - from.y * to.x};
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& c : q) c /= n;
  return q;
}

}  // namespace icosa::sim::geometry
