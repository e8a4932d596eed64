#include "sim/sensors/mounting.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/geometry/vec3_math.hpp"

namespace icosa::sim::sensors {
namespace {

using geometry::Vec3;

Vec3 normalised(const Vec3& v) { return (1.0 / geometry::norm(v)) * v; }

// The unit quaternion of the rotation whose columns are the frame's axes x, y, z
// (Shepperd's method: the largest of the four candidates keeps it well conditioned).
std::array<double, 4> quaternion_of(const Vec3& x, const Vec3& y, const Vec3& z) {
  const double m[3][3] = {{x.x, y.x, z.x}, {x.y, y.y, z.y}, {x.z, y.z, z.z}};
  const double trace = m[0][0] + m[1][1] + m[2][2];
  std::array<double, 4> q{};
  if (trace > 0.0) {
    const double s = 2.0 * std::sqrt(1.0 + trace);
    q = {0.25 * s, (m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s};
  } else if (m[0][0] > m[1][1] && m[0][0] > m[2][2]) {
    const double s = 2.0 * std::sqrt(1.0 + m[0][0] - m[1][1] - m[2][2]);
    q = {(m[2][1] - m[1][2]) / s, 0.25 * s, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s};
  } else if (m[1][1] > m[2][2]) {
    const double s = 2.0 * std::sqrt(1.0 + m[1][1] - m[0][0] - m[2][2]);
    q = {(m[0][2] - m[2][0]) / s, (m[0][1] + m[1][0]) / s, 0.25 * s, (m[1][2] + m[2][1]) / s};
  } else {
    const double s = 2.0 * std::sqrt(1.0 + m[2][2] - m[0][0] - m[1][1]);
    q = {(m[1][0] - m[0][1]) / s, (m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, 0.25 * s};
  }
  if (q[0] < 0.0) q = {-q[0], -q[1], -q[2], -q[3]};  // one of the two signs, always the same
  return q;
}

}  // namespace

std::array<double, 4> imu_mounting(const model::TensegrityModel& model, int node) {
  for (const model::RodSpec& rod : model.rods) {
    if (rod.node_a != node && rod.node_b != node) continue;
    const int other = rod.node_a == node ? rod.node_b : rod.node_a;
    const Vec3 x = normalised(model.nodes.at(node) - model.nodes.at(other));
    const double ax[3] = {std::abs(x.x), std::abs(x.y), std::abs(x.z)};
    const auto least = std::min_element(ax, ax + 3) - ax;  // the first of equals: deterministic
    const Vec3 a{least == 0 ? 1.0 : 0.0, least == 1 ? 1.0 : 0.0, least == 2 ? 1.0 : 0.0};
    const Vec3 y = normalised(geometry::cross(x, a));
    return quaternion_of(x, y, geometry::cross(x, y));
  }
  throw std::invalid_argument("node " + std::to_string(node) + " is the end of no rod of '" +
                              model.name + "'");
}

}  // namespace icosa::sim::sensors
