#include "coordination/locomotion/flop_roll/flop_state.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "sim/geometry/vec3_math.hpp"

namespace icosa::coordination::locomotion::flop_roll {
int base_face_from_contacts(const sim::model::TensegrityModel& model,
                            const std::vector<bool>& contact) {
  std::vector<int> touching;
  for (std::size_t n = 0; n < contact.size(); ++n) {
    if (contact[n]) touching.push_back(static_cast<int>(n));
  }
  if (touching.size() != 3) return -1;
  for (std::size_t f = 0; f < model.hull_faces.size(); ++f) {
    auto nodes = model.hull_faces[f].nodes;
    std::sort(nodes.begin(), nodes.end());
    if (std::equal(nodes.begin(), nodes.end(), touching.begin())) return static_cast<int>(f);
  }
  return -1;
}

int base_face_from_contacts(const sim::model::TensegrityModel& model,
                            const std::vector<bool>& contact,
                            const std::array<double, 4>& orientation) {
  const int exact = base_face_from_contacts(model, contact);
  if (exact >= 0 || std::count(contact.begin(), contact.end(), true) <= 3) return exact;
  static const double kDown = -std::cos(25.0 * 3.14159265358979323846 / 180.0);
  int best = -1;
  double lowest = kDown;
  for (std::size_t f = 0; f < model.hull_faces.size(); ++f) {
    const auto& v = model.hull_faces[f].nodes;
    if (!contact[v[0]] || !contact[v[1]] || !contact[v[2]]) continue;
    const double z = rotate(orientation, hull_face_normal(model, static_cast<int>(f))).z;
    if (z < lowest) {
      lowest = z;
      best = static_cast<int>(f);
    }
  }
  return best;
}

sim::geometry::Vec3 hull_face_normal(const sim::model::TensegrityModel& model, int face) {
  const auto& v = model.hull_faces.at(static_cast<std::size_t>(face)).nodes;
  sim::geometry::Vec3 normal =
      cross(model.nodes[v[1]] - model.nodes[v[0]], model.nodes[v[2]] - model.nodes[v[0]]);
  if (dot(normal, model.nodes[v[0]]) < 0.0) normal = -1.0 * normal;  // outward
  return (1.0 / norm(normal)) * normal;
}

FlopState flop_state_toward(const sim::model::TensegrityModel& model, int face,
                            const sim::geometry::Vec3& goal_direction) {
  if (face < 0 || static_cast<std::size_t>(face) >= model.hull_faces.size()) {
    throw std::invalid_argument("flop state: no hull face " + std::to_string(face));
  }
  const auto& v = model.hull_faces[face].nodes;
  const sim::geometry::Vec3 centre =
      (1.0 / 3.0) * (model.nodes[v[0]] + model.nodes[v[1]] + model.nodes[v[2]]);
  const sim::geometry::Vec3 normal =
      cross(model.nodes[v[1]] - model.nodes[v[0]], model.nodes[v[2]] - model.nodes[v[0]]);
  const sim::geometry::Vec3 unit_normal = (1.0 / norm(normal)) * normal;
  const sim::geometry::Vec3 goal = tangential(goal_direction, unit_normal);
  FlopState best{};
  double best_cos = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const int a = v[k], b = v[(k + 1) % 3], c = v[(k + 2) % 3];
    if (!joined_by_muscle(model, a, b)) continue;  // the open side of an isosceles face
    const sim::geometry::Vec3 outward = 0.5 * (model.nodes[a] + model.nodes[b]) - centre;
    const double cosine = dot(outward, goal) / (norm(outward) * std::max(norm(goal), 1e-300));
    if (cosine > best_cos) {
      best_cos = cosine;
      best = FlopState{a, b, c};
    }
  }
  return best;
}

}  // namespace icosa::coordination::locomotion::flop_roll
