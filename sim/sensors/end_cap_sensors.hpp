#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "sim/sensors/battery.hpp"
#include "sim/sensors/end_cap_motion.hpp"
#include "sim/sensors/noisy_channel.hpp"
#include "sim/sensors/sensor_faults.hpp"
#include "sim/world/robot_reading.hpp"

namespace icosa::sim::sensors {

// The streams of one end cap (channel numbers of channel_seed: fixed, so that a new channel
// takes a new number and leaves the others' draws alone).
enum class Channel : std::uint64_t {
  accelerometer = 0,
  gyroscope = 1,
  magnetometer = 2,
  tension0 = 3,
  tension1 = 4,
  encoder0 = 5,
  encoder1 = 6,
  torque0 = 7,
  torque1 = 8,
  sample_drops = 9,
  battery_drops = 10,
  range_drops = 11,
  beacon0 = 64,  // beacon b: 64 + b
};

// What one measure() of an end cap needs from the world.
struct EndCapInputs {
  double time_s = 0.0;
  double dt_s = 0.0;  // since the previous measure(); 0 at the first
  const world::RodState* rod = nullptr;
  const world::RobotReading* reading = nullptr;
  geometry::Vec3 gravity_m_s2;
  ActiveFaults faults;
};

// One end cap's sensors: their noisy channels, stuck values, the IMU's last velocity, its
// battery. `spec` must outlive it (RobotSensors' own copy).
class EndCapSensors {
 public:
  EndCapSensors(const model::TensegrityModel& model, int node, std::array<int, 2> cables,
                const SensorSpec& spec, std::uint64_t seed);
  EndCapSample measure(const EndCapInputs& in);
  // Ranges to the beacons within reach, noisy (in.faults are not used: a radio's own part).
  BeaconRangeSample measure_ranges(const EndCapInputs& in,
                                   const std::vector<geometry::Vec3>& beacons);
  // Whether this packet is dropped (one draw per packet from the packet kind's stream).
  bool drop(Channel packets);
  Battery& battery() { return battery_; }
  const std::array<int, 2>& cables() const { return cables_; }
  const EndCapMount& mount() const { return mount_; }
  std::uint32_t node() const { return static_cast<std::uint32_t>(mount_.node); }

 private:
  ImuReading measure_imu(const EndCapInputs& in, bool& ok);
  CableReading measure_cable(std::size_t k, const EndCapInputs& in);

  const SensorSpec* spec_;
  EndCapMount mount_;
  std::array<int, 2> cables_;
  NoisyVector accelerometer_, gyroscope_, magnetometer_;
  std::array<NoisyChannel, 2> tension_, encoder_, torque_;
  std::vector<NoisyChannel> ranges_;
  NoiseStream sample_drops_, battery_drops_, range_drops_;
  std::optional<geometry::Vec3> last_velocity_;
  geometry::Vec3 acceleration_;
  std::optional<geometry::Vec3> stuck_accelerometer_, stuck_gyroscope_, stuck_magnetometer_;
  std::array<std::optional<double>, 2> stuck_tension_, stuck_encoder_, stuck_torque_;
  std::optional<bool> stuck_contact_;
  std::optional<double> last_range_s_;
  Battery battery_;
};

}  // namespace icosa::sim::sensors
