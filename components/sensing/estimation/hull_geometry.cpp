#include "components/sensing/estimation/hull_geometry.hpp"

#include <algorithm>
#include <cmath>

#include "components/sensing/estimation/rotation_math.hpp"

namespace icosa::components::sensing::estimation {
namespace {

// The rods' mass sits symmetrically about their midpoints (tube and two equal end caps).
Eigen::Vector3d centre_of_mass(const sim::model::TensegrityModel& model) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double mass = 0.0;
  for (const auto& rod : model.rods) {
    sum +=
        rod.mass_kg * 0.5 * (to_eigen(model.nodes[rod.node_a]) + to_eigen(model.nodes[rod.node_b]));
    mass += rod.mass_kg;
  }
  if (mass <= 0.0) {
    for (const auto& node : model.nodes) sum += to_eigen(node);
    return sum / std::max<double>(1.0, static_cast<double>(model.nodes.size()));
  }
  return sum / mass;
}

}  // namespace

HullGeometry::HullGeometry(const sim::model::TensegrityModel& model) {
  const Eigen::Vector3d centre = centre_of_mass(model);
  for (const auto& node : model.nodes) nodes_.push_back(to_eigen(node) - centre);
  rod_of_node_.assign(nodes_.size(), -1);
  for (const auto& rod : model.rods) {
    const Eigen::Vector3d a = nodes_[rod.node_a], b = nodes_[rod.node_b];
    rod_of_node_[rod.node_a] = rod_of_node_[rod.node_b] = static_cast<int>(rods_.size());
    rods_.push_back(
        RodLayout{rod.node_a, rod.node_b, (b - a).normalized(), 0.5 * (a + b), rod.mass_kg});
  }
  for (const auto& face : model.hull_faces) {
    faces_.push_back(face.nodes);
    const Eigen::Vector3d a = nodes_[face.nodes[0]], b = nodes_[face.nodes[1]],
                          c = nodes_[face.nodes[2]];
    Eigen::Vector3d normal = (b - a).cross(c - a).normalized();
    if (normal.dot(a + b + c) < 0.0) normal = -normal;  // outward: away from the centre
    normals_.push_back(normal);
  }
}

int HullGeometry::face_of(std::array<int, 3> nodes) const {
  std::sort(nodes.begin(), nodes.end());
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    std::array<int, 3> face = faces_[f];
    std::sort(face.begin(), face.end());
    if (face == nodes) return static_cast<int>(f);
  }
  return -1;
}

std::pair<int, double> HullGeometry::lowest_face(const Eigen::Quaterniond& orientation) const {
  int best = -1;
  double lowest = 2.0;
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    const double z = (orientation * normals_[f]).z();
    if (z < lowest) {
      lowest = z;
      best = static_cast<int>(f);
    }
  }
  return {best, std::acos(std::clamp(-lowest, -1.0, 1.0))};
}

int HullGeometry::shared_nodes(std::size_t a, std::size_t b) const {
  int shared = 0;
  for (int n : faces_[a])
    shared += static_cast<int>(std::count(faces_[b].begin(), faces_[b].end(), n));
  return shared;
}

}  // namespace icosa::components::sensing::estimation
