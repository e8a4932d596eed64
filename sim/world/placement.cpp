#include "sim/world/placement.hpp"

#include <cmath>
#include <stdexcept>

namespace icosa::sim::world {
namespace {

using Quaternion = std::array<double, 4>;

Quaternion multiply(const Quaternion& a, const Quaternion& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

// The shortest rotation taking unit vector `from` to unit vector `to`.
Quaternion rotation_between(const geometry::Vec3& from, const geometry::Vec3& to) {
  const double dot = from.x * to.x + from.y * to.y + from.z * to.z;
  if (dot < -1.0 + 1e-12) {  // opposite: half a turn about any perpendicular axis
    const geometry::Vec3 axis = std::abs(from.x) < 0.9 ? geometry::Vec3{0.0, -from.z, from.y}
                                                       : geometry::Vec3{-from.z, 0.0, from.x};
    const double n = std::sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z);
    return {0.0, axis.x / n, axis.y / n, axis.z / n};
  }
  Quaternion q{1.0 + dot, from.y * to.z - from.z * to.y, from.z * to.x - from.x * to.z,
               from.x * to.y - from.y * to.x};
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& c : q) c /= n;
  return q;
}

}  // namespace

std::array<double, 4> face_down_orientation(const model::TensegrityModel& model, std::size_t face) {
  if (face >= model.hull_faces.size()) {
    throw std::out_of_range("model '" + model.name + "' has no hull face " + std::to_string(face));
  }
  geometry::Vec3 centroid;
  for (const int node : model.hull_faces[face].nodes) {
    centroid.x += model.nodes[node].x / 3.0;
    centroid.y += model.nodes[node].y / 3.0;
    centroid.z += model.nodes[node].z / 3.0;
  }
  const double n =
      std::sqrt(centroid.x * centroid.x + centroid.y * centroid.y + centroid.z * centroid.z);
  return rotation_between(geometry::Vec3{centroid.x / n, centroid.y / n, centroid.z / n},
                          geometry::Vec3{0, 0, -1});
}

std::array<double, 4> with_yaw(const std::array<double, 4>& q, double yaw_rad) {
  return multiply({std::cos(yaw_rad / 2), 0.0, 0.0, std::sin(yaw_rad / 2)}, q);
}

std::array<double, 4> onto_ground(const std::array<double, 4>& q, const geometry::Vec3& up) {
  return multiply(rotation_between(geometry::Vec3{0.0, 0.0, 1.0}, up), q);
}

std::size_t first_equilateral_face(const model::TensegrityModel& model) {
  for (std::size_t f = 0; f < model.hull_faces.size(); ++f) {
    if (model.hull_faces[f].muscle_edges == 3) return f;
  }
  return 0;
}

}  // namespace icosa::sim::world
