#pragma once

#include <array>
#include <cmath>

#include "sim/geometry/icosahedron.hpp"

// The few vector operations the contact geometry needs, on the plain Vec3 of
// sim/ (Simbody stays in sim/world's shard.cpp and robot_forces.cpp). Kept
// C++17-clean: those two files include it.
namespace icosa::sim::geometry {

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
inline Vec3& operator+=(Vec3& a, const Vec3& b) { return a = a + b; }
inline Vec3& operator-=(Vec3& a, const Vec3& b) { return a = a - b; }
inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
// The distance between a and b seen from above (x and y only).
inline double horizontal_distance(const Vec3& a, const Vec3& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}
// The part of `v` orthogonal to the unit vector `n`.
inline Vec3 tangential(const Vec3& v, const Vec3& n) { return v - dot(v, n) * n; }

// v turned by the unit quaternion q (w, x, y, z): v + w t + u x t with t = 2 u x v.
inline Vec3 rotate(const std::array<double, 4>& q, const Vec3& v) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double tx = 2 * (y * v.z - z * v.y), ty = 2 * (z * v.x - x * v.z),
               tz = 2 * (x * v.y - y * v.x);
  return {v.x + w * tx + (y * tz - z * ty), v.y + w * ty + (z * tx - x * tz),
          v.z + w * tz + (x * ty - y * tx)};
}
// v turned by the inverse of the unit quaternion q.
inline Vec3 unrotate(const std::array<double, 4>& q, const Vec3& v) {
  return rotate({q[0], -q[1], -q[2], -q[3]}, v);
}

}  // namespace icosa::sim::geometry
