#pragma once

#include <Eigen/Dense>
#include <array>
#include <cmath>

#include "sim/geometry/icosahedron.hpp"

// Conversions between the plain (w, x, y, z) and Vec3 of sim/ and Eigen, and the exponential
// map of the error-state filters.
namespace icosa::components::sensing::estimation {

inline Eigen::Quaterniond to_eigen(const std::array<double, 4>& q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
}
inline std::array<double, 4> to_array(const Eigen::Quaterniond& q) {
  const Eigen::Quaterniond n = q.w() < 0.0 ? Eigen::Quaterniond(-q.coeffs()) : q;
  return {n.w(), n.x(), n.y(), n.z()};
}
inline Eigen::Vector3d to_eigen(const sim::geometry::Vec3& v) { return {v.x, v.y, v.z}; }
inline sim::geometry::Vec3 to_vec3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

// The rotation by the vector `theta` (axis times angle) as a unit quaternion.
inline Eigen::Quaterniond rotation_exp(const Eigen::Vector3d& theta) {
  const double angle = theta.norm();
  if (angle < 1e-12)
    return Eigen::Quaterniond(1.0, 0.5 * theta.x(), 0.5 * theta.y(), 0.5 * theta.z()).normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, theta / angle));
}

// The angle (rad) between two orientations.
inline double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return 2.0 * std::acos(std::min(1.0, std::abs(a.dot(b))));
}

inline std::array<double, 9> to_row_major(const Eigen::Matrix3d& m) {
  std::array<double, 9> out{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out[3 * r + c] = m(r, c);
  }
  return out;
}

}  // namespace icosa::components::sensing::estimation
