#include "components/sensing/estimate_message.hpp"

#include <cmath>

#include "components/runtime/message_time.hpp"
#include "components/vector_message.hpp"

namespace icosa::components::sensing {
namespace {

const char* condition_name(estimation::SensorCondition condition) {
  switch (condition) {
    case estimation::SensorCondition::ok:
      return "ok";
    case estimation::SensorCondition::dead:
      return "dead";
    case estimation::SensorCondition::stuck:
      return "stuck";
    case estimation::SensorCondition::inconsistent:
      return "inconsistent";
  }
  return "?";
}

// "imu dead, tension1 stuck" for the sensors of `health` that are not ok.
std::string degraded_parts(const estimation::EndCapHealth& health) {
  std::string out;
  const auto add = [&out](const std::string& part, estimation::SensorCondition condition) {
    if (condition == estimation::SensorCondition::ok) return;
    out += (out.empty() ? "" : ", ") + part + " " + condition_name(condition);
  };
  add("imu", health.imu);
  add("contact switch", health.contact);
  add("tension0", health.tension[0]);
  add("tension1", health.tension[1]);
  if (health.missing_fraction > kMissingDegraded) {
    out += (out.empty() ? "" : ", ") +
           std::to_string(static_cast<int>(std::lround(100.0 * health.missing_fraction))) +
           " % of samples missing";
  }
  return out;
}

}  // namespace

bool degraded(const estimation::EndCapHealth& health) { return !degraded_parts(health).empty(); }

std::string describe_health(const estimation::RobotEstimate& estimate) {
  std::string out;
  for (std::size_t n = 0; n < estimate.health.size(); ++n) {
    const std::string parts = degraded_parts(estimate.health[n]);
    if (!parts.empty())
      out += (out.empty() ? "" : "; ") + ("end cap " + std::to_string(n) + ": ") + parts;
  }
  return out;
}

msg::RobotState state_message(std::uint32_t robot_id, const estimation::RobotEstimate& estimate) {
  msg::RobotState state;
  state.robot_id(robot_id);
  state.stamp(runtime::to_message_time(runtime::from_seconds(estimate.time_s)));
  state.body_pose().position_m() = vector_message(estimate.position_m);
  state.body_pose().orientation() = quaternion_message(estimate.orientation);
  state.body_velocity().linear_m_s() = vector_message(estimate.velocity_m_s);
  state.body_velocity().angular_rad_s() = vector_message(estimate.angular_velocity_rad_s);
  state.position_covariance(estimate.position_covariance);
  state.orientation_covariance(estimate.orientation_covariance);
  state.base_face(static_cast<std::int16_t>(estimate.base_face));
  state.base_face_source(static_cast<std::uint8_t>(estimate.base_face_source));
  std::uint16_t degraded_caps = 0;
  for (std::size_t n = 0; n < estimate.node_in_contact.size() && n < 12; ++n) {
    state.rod_end_in_contact()[n] = estimate.node_in_contact[n];
    if (degraded(estimate.health[n])) degraded_caps |= static_cast<std::uint16_t>(1u << n);
  }
  state.leaning(estimate.leaning);
  state.degraded_end_caps(degraded_caps);
  state.source(0);
  return state;
}

}  // namespace icosa::components::sensing
