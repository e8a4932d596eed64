#include "sim/world/placement.hpp"

#include <cmath>
#include <stdexcept>

#include "sim/geometry/quaternion.hpp"

namespace icosa::sim::world {

using geometry::multiply;
using geometry::rotation_between;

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
