#include "sim/world/reading_json.hpp"

namespace icosa::sim::world {
namespace {

nlohmann::ordered_json xyz(const geometry::Vec3& v) { return {v.x, v.y, v.z}; }

}  // namespace

nlohmann::ordered_json to_json(const RobotReading& r) {
  nlohmann::ordered_json out;
  out["time_s"] = r.time_s;
  out["centre_of_mass_m"] = xyz(r.centre_of_mass_m);
  out["velocity_m_s"] = xyz(r.velocity_m_s);
  out["orientation_wxyz"] = r.orientation;
  out["angular_velocity_rad_s"] = xyz(r.angular_velocity_rad_s);
  out["base_face"] = r.base_face;
  out["infeasible"] = r.infeasible;
  out["contacts"] = {{"shafts_on_ground", r.shaft_contacts},
                     {"own_rod_pairs", r.rod_contacts},
                     {"other_robot_rod_pairs", r.robot_contacts},
                     {"rod_ends_and_shafts_on_obstacles", r.obstacle_contacts}};
  auto& nodes = out["nodes"] = nlohmann::ordered_json::array();
  for (std::size_t n = 0; n < r.nodes_m.size(); ++n) {
    nodes.push_back({{"position_m", xyz(r.nodes_m[n])},
                     {"in_contact", static_cast<bool>(r.node_in_contact[n])},
                     {"slipping", n < r.node_slipping.size() && r.node_slipping[n]},
                     {"on_obstacle", n < r.node_on_obstacle.size() && r.node_on_obstacle[n]},
                     {"contact_force_n", r.node_contact_force_n[n]}});
  }
  auto& muscles = out["muscles"] = nlohmann::ordered_json::array();
  for (const auto& m : r.muscles) {
    muscles.push_back({{"rest_length_m", m.rest_length_m},
                       {"length_m", m.length_m},
                       {"tension_n", m.tension_n},
                       {"motor_power_w", m.motor_power_w}});
  }
  out["energy_j"] = {{"kinetic", r.kinetic_energy_j},
                     {"elastic", r.elastic_energy_j},
                     {"gravity", r.gravity_energy_j},
                     {"total", r.kinetic_energy_j + r.elastic_energy_j + r.gravity_energy_j}};
  return out;
}

}  // namespace icosa::sim::world
