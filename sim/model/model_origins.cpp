#include "sim/model/model_origins.hpp"

namespace icosa::sim::model::detail {

void record_origin(TensegrityModel& model, const std::string& key, const config::YamlField& field) {
  model.origins[key] = field.location();
}

config::ConfigLocation locate(const TensegrityModel& model, const std::string& key) {
  std::string prefix = key;
  while (!prefix.empty()) {
    if (const auto found = model.origins.find(prefix); found != model.origins.end()) {
      return found->second;
    }
    // Drop the last ".field" or "[index]".
    const auto cut = prefix.find_last_of(".[");
    if (cut == std::string::npos) break;
    prefix.resize(cut);
  }
  return config::ConfigLocation{model.source_file, 0, 0, key};
}

void fail_at(const TensegrityModel& model, const std::string& key, const std::string& problem) {
  throw config::ConfigError(locate(model, key), problem);
}

std::string describe_rod(const TensegrityModel& model, std::size_t index) {
  return "rods[" + std::to_string(index) + "] (" + model.rods[index].name + ")";
}

std::string describe_muscle(const TensegrityModel& model, std::size_t index) {
  return "muscles[" + std::to_string(index) + "] (" + model.muscles[index].name + ")";
}

bool read_number(TensegrityModel& model, const std::string& model_key,
                 const config::YamlField& field, const std::string& key, double& value) {
  const config::YamlField child = field.child(key);
  if (!child.defined()) return false;
  value = child.as<double>();
  record_origin(model, model_key, child);
  return true;
}

void read_motor(TensegrityModel& model, const config::YamlField& motor) {
  motor.expect_keys({"speed_m_s", "tension_limit_n", "min_rest_length_m", "max_rest_length_m"});
  MotorSpec& spec = model.motor;
  read_number(model, "motor.speed_m_s", motor, "speed_m_s", spec.speed_m_s);
  read_number(model, "motor.tension_limit_n", motor, "tension_limit_n", spec.tension_limit_n);
  read_number(model, "motor.min_rest_length_m", motor, "min_rest_length_m", spec.min_rest_length_m);
  read_number(model, "motor.max_rest_length_m", motor, "max_rest_length_m", spec.max_rest_length_m);
}

void read_contact(TensegrityModel& model, const config::YamlField& contact) {
  contact.expect_keys({"stiffness_n_m", "dissipation_s_m", "static_friction", "dynamic_friction",
                       "friction_stiffness_n_m", "friction_damping_n_s_m", "friction_at"});
  ContactSpec& spec = model.contact;
  read_number(model, "contact.stiffness_n_m", contact, "stiffness_n_m", spec.stiffness_n_m);
  read_number(model, "contact.dissipation_s_m", contact, "dissipation_s_m", spec.dissipation_s_m);
  read_number(model, "contact.static_friction", contact, "static_friction", spec.static_friction);
  read_number(model, "contact.dynamic_friction", contact, "dynamic_friction",
              spec.dynamic_friction);
  read_number(model, "contact.friction_stiffness_n_m", contact, "friction_stiffness_n_m",
              spec.friction_stiffness_n_m);
  read_number(model, "contact.friction_damping_n_s_m", contact, "friction_damping_n_s_m",
              spec.friction_damping_n_s_m);
  if (const config::YamlField at = contact.child("friction_at"); at.defined()) {
    const std::string where = at.as<std::string>();
    if (where != "axis" && where != "surface") {
      at.fail("friction_at must be axis or surface, not '" + where + "'");
    }
    spec.friction_at =
        where == "surface" ? ContactSpec::FrictionAt::surface : ContactSpec::FrictionAt::axis;
    record_origin(model, "contact.friction_at", at);
  }
}

}  // namespace icosa::sim::model::detail
