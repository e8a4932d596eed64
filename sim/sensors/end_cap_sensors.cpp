#include "sim/sensors/end_cap_sensors.hpp"

#include "sim/geometry/vec3_math.hpp"

namespace icosa::sim::sensors {
namespace {

std::uint64_t seed_of(std::uint64_t seed, int node, Channel channel) {
  return channel_seed(seed, static_cast<std::uint64_t>(node), static_cast<std::uint64_t>(channel));
}

Channel numbered(Channel first, std::size_t k) {
  return static_cast<Channel>(static_cast<std::uint64_t>(first) + k);
}

}  // namespace

EndCapSensors::EndCapSensors(const model::TensegrityModel& model, int node,
                             std::array<int, 2> cables, const SensorSpec& spec, std::uint64_t seed)
    : spec_(&spec),
      mount_(end_cap_mount(model, node)),
      cables_(cables),
      accelerometer_(spec.accelerometer, seed_of(seed, node, Channel::accelerometer)),
      gyroscope_(spec.gyroscope, seed_of(seed, node, Channel::gyroscope)),
      magnetometer_(spec.magnetometer, seed_of(seed, node, Channel::magnetometer)),
      sample_drops_(seed_of(seed, node, Channel::sample_drops)),
      battery_drops_(seed_of(seed, node, Channel::battery_drops)),
      range_drops_(seed_of(seed, node, Channel::range_drops)),
      battery_(spec.battery) {
  for (std::size_t k = 0; k < kCablesPerEndCap; ++k) {
    tension_[k] = NoisyChannel(spec.tension, seed_of(seed, node, numbered(Channel::tension0, k)));
    encoder_[k] = NoisyChannel(spec.encoder, seed_of(seed, node, numbered(Channel::encoder0, k)));
    torque_[k] = NoisyChannel(spec.torque, seed_of(seed, node, numbered(Channel::torque0, k)));
  }
  for (std::size_t b = 0; b < spec.beacons.size(); ++b) {
    ranges_.emplace_back(spec.beacon_range.noise,
                         seed_of(seed, node, numbered(Channel::beacon0, b)));
  }
}

bool EndCapSensors::drop(Channel packets) {
  NoiseStream& stream = packets == Channel::battery_drops ? battery_drops_
                        : packets == Channel::range_drops ? range_drops_
                                                          : sample_drops_;
  return stream.uniform() < spec_->drop_probability;
}

// The acceleration is the change of the mounting point's velocity since the previous sample
// over the time between: what an IMU's decimation filter reports at 100 Hz, the mean
// acceleration over the sample period (not the instant's). 0 at the first sample.
ImuReading EndCapSensors::measure_imu(const EndCapInputs& in, bool& ok) {
  const EndCapMotion motion = end_cap_motion(mount_, *in.rod);
  if (last_velocity_ && in.dt_s > 0.0) {
    acceleration_ = (1.0 / in.dt_s) * (motion.velocity_m_s - *last_velocity_);
  }
  last_velocity_ = motion.velocity_m_s;
  const ImuReading ideal =
      ideal_imu(motion, acceleration_, in.gravity_m_s2, spec_->magnetic_field_ut);
  const geometry::Vec3 zero{};
  ImuReading out;
  out.specific_force_m_s2 = faulted(fault_of(in.faults, SensedPart::accelerometer),
                                    accelerometer_.read(ideal.specific_force_m_s2, in.dt_s),
                                    stuck_accelerometer_, zero, ok);
  out.angular_rate_rad_s =
      faulted(fault_of(in.faults, SensedPart::gyroscope),
              gyroscope_.read(ideal.angular_rate_rad_s, in.dt_s), stuck_gyroscope_, zero, ok);
  out.magnetic_field_ut =
      faulted(fault_of(in.faults, SensedPart::magnetometer),
              magnetometer_.read(ideal.magnetic_field_ut, in.dt_s), stuck_magnetometer_, zero, ok);
  return out;
}

CableReading EndCapSensors::measure_cable(std::size_t k, const EndCapInputs& in) {
  const int m = cables_[k];
  const world::MuscleReading& muscle = in.reading->muscles.at(static_cast<std::size_t>(m));
  const auto& tension_fault =
      fault_of(in.faults, k == 0 ? SensedPart::tension0 : SensedPart::tension1);
  const auto& motor_fault = fault_of(in.faults, k == 0 ? SensedPart::motor0 : SensedPart::motor1);
  CableReading out;
  out.muscle = m;
  out.tension_n = faulted(tension_fault, tension_[k].read(muscle.tension_n, in.dt_s),
                          stuck_tension_[k], 0.0, out.tension_ok);
  out.rest_length_m = faulted(motor_fault, encoder_[k].read(muscle.rest_length_m, in.dt_s),
                              stuck_encoder_[k], 0.0, out.motor_ok);
  const double torque = muscle.tension_n * spec_->spool_radius_m;
  out.motor_torque_n_m =
      faulted(motor_fault, torque_[k].read(torque, in.dt_s), stuck_torque_[k], 0.0, out.motor_ok);
  return out;
}

EndCapSample EndCapSensors::measure(const EndCapInputs& in) {
  EndCapSample out;
  out.end_cap = static_cast<std::uint32_t>(mount_.node);
  out.time_s = in.time_s;
  out.imu = measure_imu(in, out.imu_ok);
  for (std::size_t k = 0; k < kCablesPerEndCap; ++k) out.cables[k] = measure_cable(k, in);
  const auto n = static_cast<std::size_t>(mount_.node);
  const bool pressed = in.reading->node_in_contact.at(n) &&
                       in.reading->node_contact_force_n.at(n) >= spec_->contact.threshold_n;
  out.contact = faulted(fault_of(in.faults, SensedPart::contact), pressed, stuck_contact_, false,
                        out.contact_ok);
  return out;
}

BeaconRangeSample EndCapSensors::measure_ranges(const EndCapInputs& in,
                                                const std::vector<geometry::Vec3>& beacons) {
  const geometry::Vec3 at = end_cap_motion(mount_, *in.rod).position_m;
  const double dt = last_range_s_ ? in.time_s - *last_range_s_ : 0.0;  // ranges run slower
  last_range_s_ = in.time_s;
  BeaconRangeSample out{static_cast<std::uint32_t>(mount_.node), in.time_s, {}};
  for (std::size_t b = 0; b < beacons.size(); ++b) {
    const double range = geometry::norm(beacons[b] - at);
    const double measured = ranges_[b].read(range, dt);  // drawn in or out of reach
    if (range <= spec_->beacon_range.max_range_m) {
      out.ranges.push_back({static_cast<std::uint32_t>(b), measured});
    }
  }
  return out;
}

}  // namespace icosa::sim::sensors
