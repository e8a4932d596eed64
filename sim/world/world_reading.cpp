#include "sim/world/world_reading.hpp"

#include <set>

#include "sim/world/body_orientation.hpp"

namespace icosa::sim::world {
namespace {

// Per rod end and per shaft: in contact, how hard, slipping, on an obstacle.
// Returns the rod ends in contact.
std::vector<int> read_contacts(const model::TensegrityModel& model, const RobotRuntime& runtime,
                               RobotReading& out) {
  std::vector<int> touching;
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    const bool contact = runtime.contact_force_n[n] > 0.0 || runtime.penetration_m[n] > 0.0;
    out.node_in_contact.push_back(contact);
    out.node_contact_force_n.push_back(runtime.contact_force_n[n]);
    out.node_slipping.push_back(contact && runtime.slipping[n]);
    out.node_on_obstacle.push_back(contact && runtime.on_obstacle[n]);
    if (contact) touching.push_back(static_cast<int>(n));
  }
  for (std::size_t k = 0; k < model.rods.size(); ++k) {
    out.shaft_contacts += runtime.penetration_m[model.nodes.size() + k] > 0.0 ? 1 : 0;
  }
  for (std::size_t slot = 0; slot < runtime.on_obstacle.size(); ++slot) {
    out.obstacle_contacts += runtime.on_obstacle[slot] ? 1 : 0;
  }
  out.rod_contacts = runtime.rod_contacts;
  out.robot_contacts = runtime.state.robot_contacts;
  return touching;
}

void read_muscles(const model::TensegrityModel& model, const RobotRuntime& runtime,
                  RobotReading& out) {
  const RobotState& robot = runtime.state;
  for (std::size_t i = 0; i < model.muscles.size(); ++i) {
    const double stretch = runtime.lengths_m[i] - robot.rest_lengths_m[i];
    const bool taut = robot.muscle_enabled[i] && stretch > 0.0;
    out.muscles.push_back(MuscleReading{robot.rest_lengths_m[i], runtime.lengths_m[i],
                                        runtime.tensions_n[i],
                                        runtime.tensions_n[i] * robot.reel_speed_m_s[i]});
    if (taut) out.elastic_energy_j += 0.5 * model.muscles[i].stiffness_n_m * stretch * stretch;
  }
}

// The hull face whose three nodes are exactly the ones touching; -1 if none.
int base_face(const model::TensegrityModel& model, const std::vector<int>& touching) {
  if (touching.size() != 3) return -1;
  int found = -1;
  const std::set<int> contact_set(touching.begin(), touching.end());
  for (std::size_t f = 0; f < model.hull_faces.size(); ++f) {
    const auto& face = model.hull_faces[f].nodes;
    if (contact_set == std::set<int>(face.begin(), face.end())) found = static_cast<int>(f);
  }
  return found;
}

}  // namespace

void read_contacts_and_muscles(const model::TensegrityModel& model, const RobotRuntime& runtime,
                               RobotReading& out) {
  const std::vector<int> touching = read_contacts(model, runtime, out);
  out.elastic_energy_j += runtime.contact_energy_j;
  out.orientation = best_fit_orientation(model.nodes, out.nodes_m);
  read_muscles(model, runtime, out);
  out.base_face = base_face(model, touching);
  out.infeasible = runtime.state.infeasible;
}

}  // namespace icosa::sim::world
