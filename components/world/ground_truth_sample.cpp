#include "components/world/ground_truth_sample.hpp"

#include <algorithm>

#include "components/vector_message.hpp"

namespace icosa::components::world {
msg::GroundTruth ground_truth_sample(const sim::world::RobotReading& reading,
                                     std::uint32_t robot_id, const msg::Time& stamp) {
  msg::GroundTruth state;
  state.robot_id(robot_id);
  state.stamp(stamp);
  state.body_pose().position_m() = vector_message(reading.centre_of_mass_m);
  state.body_pose().orientation() = quaternion_message(reading.orientation);
  state.body_velocity().linear_m_s() = vector_message(reading.velocity_m_s);
  state.body_velocity().angular_rad_s() = vector_message(reading.angular_velocity_rad_s);
  for (std::size_t n = 0; n < reading.nodes_m.size() && n < 12; ++n) {
    state.rod_end_positions_m()[n] = vector_message(reading.nodes_m[n]);
    state.rod_end_in_contact()[n] = reading.node_in_contact[n];
    state.rod_end_contact_force_n()[n] = reading.node_contact_force_n[n];
    state.rod_end_on_obstacle()[n] = reading.node_on_obstacle[n];
  }
  state.base_face(static_cast<int16_t>(reading.base_face));
  state.robot_contacts(static_cast<uint16_t>(std::clamp(reading.robot_contacts, 0, 0xFFFF)));
  return state;
}

msg::MuscleState muscle_state_sample(const sim::world::RobotReading& reading,
                                     std::uint32_t robot_id, const msg::Time& stamp) {
  msg::MuscleState muscles;
  muscles.robot_id(robot_id);
  muscles.stamp(stamp);
  for (std::size_t i = 0; i < reading.muscles.size() && i < 24; ++i) {
    muscles.rest_lengths_m()[i] = reading.muscles[i].rest_length_m;
    muscles.lengths_m()[i] = reading.muscles[i].length_m;
    muscles.tensions_n()[i] = reading.muscles[i].tension_n;
  }
  return muscles;
}

}  // namespace icosa::components::world
