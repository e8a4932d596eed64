#include "components/sensing/sensor_messages.hpp"

#include <algorithm>

#include "components/runtime/message_time.hpp"
#include "components/vector_message.hpp"

namespace icosa::components::sensing {
namespace {

msg::Time stamp_of(double time_s) {
  return runtime::to_message_time(runtime::from_seconds(time_s));
}

// Beacon ranges a sample can carry (idl/beacon_ranges.idl's bound).
constexpr std::size_t kMaxRanges = 16;

}  // namespace

msg::EndCapSensors end_cap_message(std::uint32_t robot_id, const sim::sensors::EndCapSample& s) {
  msg::EndCapSensors out;
  out.robot_id(robot_id);
  out.end_cap(static_cast<std::uint16_t>(s.end_cap));
  out.stamp(stamp_of(s.time_s));
  out.specific_force_m_s2(vector_message(s.imu.specific_force_m_s2));
  out.angular_rate_rad_s(vector_message(s.imu.angular_rate_rad_s));
  out.magnetic_field_ut(vector_message(s.imu.magnetic_field_ut));
  out.imu_ok(s.imu_ok);
  for (std::size_t k = 0; k < sim::sensors::kCablesPerEndCap; ++k) {
    const sim::sensors::CableReading& cable = s.cables[k];
    out.cable()[k] = static_cast<std::uint16_t>(std::max(cable.muscle, 0));
    out.tension_n()[k] = cable.tension_n;
    out.rest_length_m()[k] = cable.rest_length_m;
    out.motor_torque_n_m()[k] = cable.motor_torque_n_m;
    out.tension_ok()[k] = cable.tension_ok;
    out.motor_ok()[k] = cable.motor_ok;
  }
  out.contact(s.contact);
  out.contact_ok(s.contact_ok);
  return out;
}

sim::sensors::EndCapSample end_cap_sample(const msg::EndCapSensors& message) {
  sim::sensors::EndCapSample s;
  s.end_cap = message.end_cap();
  s.time_s = runtime::seconds_of(message.stamp());
  s.imu.specific_force_m_s2 = vec_of(message.specific_force_m_s2());
  s.imu.angular_rate_rad_s = vec_of(message.angular_rate_rad_s());
  s.imu.magnetic_field_ut = vec_of(message.magnetic_field_ut());
  s.imu_ok = message.imu_ok();
  for (std::size_t k = 0; k < sim::sensors::kCablesPerEndCap; ++k) {
    sim::sensors::CableReading& cable = s.cables[k];
    cable.muscle = message.cable()[k];
    cable.tension_n = message.tension_n()[k];
    cable.rest_length_m = message.rest_length_m()[k];
    cable.motor_torque_n_m = message.motor_torque_n_m()[k];
    cable.tension_ok = message.tension_ok()[k];
    cable.motor_ok = message.motor_ok()[k];
  }
  s.contact = message.contact();
  s.contact_ok = message.contact_ok();
  return s;
}

msg::BatteryState battery_message(std::uint32_t robot_id, const sim::sensors::BatterySample& s) {
  msg::BatteryState out;
  out.robot_id(robot_id);
  out.end_cap(static_cast<std::uint16_t>(s.end_cap));
  out.stamp(stamp_of(s.time_s));
  out.state_of_charge(s.state_of_charge);
  out.energy_used_j(s.energy_used_j);
  out.power_w(s.power_w);
  return out;
}

msg::BeaconRanges beacon_message(std::uint32_t robot_id,
                                 const sim::sensors::BeaconRangeSample& sample) {
  msg::BeaconRanges out;
  out.robot_id(robot_id);
  out.end_cap(static_cast<std::uint16_t>(sample.end_cap));
  out.stamp(stamp_of(sample.time_s));
  for (std::size_t i = 0; i < sample.ranges.size() && i < kMaxRanges; ++i) {
    msg::BeaconRange range;
    range.beacon(static_cast<std::uint16_t>(sample.ranges[i].beacon));
    range.range_m(sample.ranges[i].range_m);
    out.ranges().push_back(range);
  }
  return out;
}

sim::sensors::BeaconRangeSample beacon_sample(const msg::BeaconRanges& message) {
  sim::sensors::BeaconRangeSample s;
  s.end_cap = message.end_cap();
  s.time_s = runtime::seconds_of(message.stamp());
  for (const msg::BeaconRange& range : message.ranges()) {
    s.ranges.push_back({range.beacon(), range.range_m()});
  }
  return s;
}

}  // namespace icosa::components::sensing
