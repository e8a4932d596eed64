#include "coordination/locomotion/physical_checks.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

namespace icosa::coordination::locomotion {

nlohmann::ordered_json to_json(const PhysicalChecks& c) {
  return {{"loaded_contact_steps", c.loaded_contact_steps},
          {"slipping_fraction_of_loaded_contacts", c.slipping_fraction},
          {"slipping_fraction_of_load", c.slipping_load_fraction},
          {"slip_distance_m", c.slip_distance_m},
          {"rod_contact_steps", c.rod_contact_steps},
          {"shaft_contact_steps", c.shaft_contact_steps},
          {"deepest_penetration_m", c.deepest_penetration_m},
          {"tension_limit_n", c.tension_limit_n},
          {"time_over_tension_limit_s", c.time_over_limit_s}};
}

PhysicalCheckRecorder::PhysicalCheckRecorder(const sim::model::TensegrityModel& model,
                                             const sim::world::Terrain& terrain, double step_s,
                                             const sim::world::RobotReading& start)
    : model_(model), terrain_(terrain), step_s_(step_s), previous_nodes_(start.nodes_m) {
  checks_.tension_limit_n = model.motor.tension_limit_n;
}

void PhysicalCheckRecorder::observe(const sim::world::RobotReading& s) {
  for (std::size_t n = 0; n < s.nodes_m.size(); ++n) {
    const double radius = model_.rods[n / 2].radius_m;
    const double ground = terrain_.height(s.nodes_m[n].x, s.nodes_m[n].y);
    checks_.deepest_penetration_m =
        std::max(checks_.deepest_penetration_m, radius - (s.nodes_m[n].z - ground));
    if (s.node_in_contact[n] && s.node_contact_force_n[n] >= 1.0) {
      ++checks_.loaded_contact_steps;
      load_ += s.node_contact_force_n[n];
      if (s.node_slipping[n]) {
        ++checks_.slipping_contact_steps;
        slipping_load_ += s.node_contact_force_n[n];
        checks_.slip_distance_m += std::hypot(s.nodes_m[n].x - previous_nodes_[n].x,
                                              s.nodes_m[n].y - previous_nodes_[n].y);
      }
    }
  }
  previous_nodes_ = s.nodes_m;
  if (s.rod_contacts > 0) ++checks_.rod_contact_steps;
  if (s.shaft_contacts > 0) ++checks_.shaft_contact_steps;
  double most = 0.0;
  for (const auto& muscle : s.muscles) most = std::max(most, muscle.tension_n);
  if (most > checks_.tension_limit_n) checks_.time_over_limit_s += step_s_;
}

PhysicalChecks PhysicalCheckRecorder::result() const {
  PhysicalChecks out = checks_;
  out.slipping_fraction = out.loaded_contact_steps
                              ? static_cast<double>(out.slipping_contact_steps) /
                                    static_cast<double>(out.loaded_contact_steps)
                              : 0.0;
  out.slipping_load_fraction = load_ > 0.0 ? slipping_load_ / load_ : 0.0;
  return out;
}

}  // namespace icosa::coordination::locomotion
