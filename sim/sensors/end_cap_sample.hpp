#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "sim/geometry/icosahedron.hpp"

// What one SUPERball end cap measures (dissertation 7.4: per end cap a motor with a torque
// sensor, two tensile force transducers, a 9-axis IMU, a battery, a radio), as plain values:
// the sensor models of the world produce them, the state estimator consumes them, and the
// DDS topics of components/ carry them field for field (the contract a real robot implements:
// docs/sensing.md).
namespace icosa::sim::sensors {

// Every end cap carries the transducers (and encoders, and motor torque) of two cables.
inline constexpr std::size_t kCablesPerEndCap = 2;

// The 9-axis IMU, in the end cap's sensor frame (imu_mounting()).
struct ImuReading {
  geometry::Vec3 specific_force_m_s2;  // acceleration minus gravity: +9.81 up when at rest
  geometry::Vec3 angular_rate_rad_s;
  geometry::Vec3 magnetic_field_ut;  // microtesla
};

// One of the two cables an end cap carries: its tension transducer and its motor.
struct CableReading {
  int muscle = -1;                // the model's muscle index
  double tension_n = 0.0;         // the tension transducer
  double rest_length_m = 0.0;     // the motor's encoder, as the rest length it sets
  double motor_torque_n_m = 0.0;  // the motor's torque sensor
  bool tension_ok = true;         // false: the firmware reads no transducer (a dead part)
  bool motor_ok = true;           // false: no encoder or torque reading
};

// The 100 Hz sample of one end cap (the world's `end_cap_sensors` topic).
struct EndCapSample {
  std::uint32_t end_cap = 0;  // the model's node index
  double time_s = 0.0;        // when it was measured (it arrives `latency` later)
  ImuReading imu;
  bool imu_ok = true;  // false: the firmware reads no IMU (a dead part)
  std::array<CableReading, kCablesPerEndCap> cables;
  bool contact = false;  // the pressure switch under the end cap's shell
  bool contact_ok = true;
};

// The 1 Hz battery report of one end cap.
struct BatterySample {
  std::uint32_t end_cap = 0;
  double time_s = 0.0;
  double state_of_charge = 1.0;  // 0..1
  double energy_used_j = 0.0;    // since the start
  double power_w = 0.0;          // mean electrical draw over the last report period
};

// One end cap's ranges to the fixed beacons in range, 10 Hz (optional: a world with beacons).
struct BeaconRange {
  std::uint32_t beacon = 0;  // index into the world's beacons
  double range_m = 0.0;
};
struct BeaconRangeSample {
  std::uint32_t end_cap = 0;
  double time_s = 0.0;
  std::vector<BeaconRange> ranges;
};

}  // namespace icosa::sim::sensors
