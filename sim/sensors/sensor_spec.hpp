#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sim/geometry/icosahedron.hpp"

// The configuration of a world's sensor models (a world file's `sensors:`, read by
// sensor_file.hpp). The defaults are SUPERball's parts as their datasheets give them; every
// default names its source here and in docs/sensing.md. Plain values only: this header stays
// light.
namespace icosa::sim::sensors {

// The error model of one scalar channel (each axis of a vector sensor is one), in the
// channel's unit: reading = round((true + bias + white) / quantum) * quantum, where bias is
// drawn once at start (bias_sigma) and then walks (bias_drift_sigma per sqrt(s)).
struct ChannelNoise {
  double white_sigma = 0.0;       // per sample, at the sample rate
  double bias_sigma = 0.0;        // the residual bias after start-up calibration
  double bias_drift_sigma = 0.0;  // random walk of the bias, per sqrt(second)
  double quantum = 0.0;           // one LSB; 0: not quantised
};

inline constexpr double kPi = 3.14159265358979323846;

// InvenSense MPU-9150 (product specification PS-MPU-9150A-00 rev 4.3), at the 100 Hz sample
// rate with its low-pass filter near 50 Hz: white sigma = noise density * sqrt(50 Hz).
// Accelerometer: 400 ug/sqrt(Hz) -> 0.0277 m/s^2; +-2 g at 16384 LSB/g -> 5.99e-4 m/s^2.
// The zero-g offset (+-80 mg before calibration) is assumed calibrated at start-up to about
// 2 mg (0.02 m/s^2); drift 1e-4 m/s^2 per sqrt(s) (an assumption: the datasheet gives none).
inline constexpr ChannelNoise kMpu9150Accelerometer{0.0277, 0.02, 1e-4, 9.80665 / 16384.0};
// Gyroscope: 0.005 deg/s/sqrt(Hz) -> 6.17e-4 rad/s; +-250 deg/s at 131 LSB/(deg/s) ->
// 1.33e-4 rad/s. Zero-rate offset (+-20 deg/s raw) calibrated at rest to about 0.1 deg/s
// (1.7e-3 rad/s); drift 1e-4 rad/s per sqrt(s) (an assumption).
inline constexpr ChannelNoise kMpu9150Gyroscope{6.17e-4, 1.7e-3, 1e-4, kPi / (180.0 * 131.0)};
// AK8975 magnetometer (in the MPU-9150): 0.3 uT/LSB; noise assumed 1 LSB, residual hard-iron
// bias after calibration 1 uT, no drift.
inline constexpr ChannelNoise kAk8975Magnetometer{0.3, 1.0, 0.0, 0.3};
// A 500 N load cell (SUPERball's transducer rating) on a 24-bit bridge ADC: the ADC's
// input noise is far below the cell's, so the noise is the cell's: 0.05 N (1e-4 of full
// scale); tare error after start-up zeroing 0.5 N (0.1 % FS: creep and temperature);
// drift 0.01 N per sqrt(s); LSB 1000 N / 2^24 (bipolar +-500 N).
inline constexpr ChannelNoise kLoadCell500N{0.05, 0.5, 0.01, 1000.0 / 16777216.0};
// The motor encoder, as a rest length: a 4096-count magnetic encoder on the motor behind a
// 33:1 gearbox and the spool (kSpoolRadius) -> LSB 2 pi r / (4096 * 33) = 5.6e-7 m; the
// homing error of the zero length 2 mm; no white noise or drift (counts do not wander).
inline constexpr double kSpoolRadius_m = 0.012;
inline constexpr ChannelNoise kMotorEncoder{0.0, 0.002, 0.0,
                                            2.0 * kPi* kSpoolRadius_m / (4096.0 * 33.0)};
// The motor's torque sensor (at the spool, N m): an assumption of 0.5 % of the 3.6 N m that
// the 300 N tension limit makes at the spool (0.02 N m), bias 0.05 N m, LSB 1 mN m.
inline constexpr ChannelNoise kTorqueSensor{0.02, 0.05, 0.0, 0.001};

// The pressure switch under each end cap's shell: on while the contact force reaches the
// threshold. 5 N: above the brushes of a rolling cap, well under a resting cap's load
// (SUPERball's ~18 kg on three caps: ~60 N each).
struct ContactSwitchSpec {
  double threshold_n = 5.0;
};

// The end cap's battery: electrical draw = for each carried cable max(0, motor power) /
// drive_efficiency + holding_loss_w_per_n_m2 * torque^2, plus idle_w for the electronics.
struct BatterySpec {
  double capacity_wh = 70.0;  // dissertation 7.4: about 70 Wh per end cap
  // Brushless motor ~0.85 times a planetary gearbox ~0.7 (typical catalogue values).
  double drive_efficiency = 0.6;
  // Copper loss R I^2 with I = torque / (k_t G): R / (k_t G)^2 for a 100 W brushless motor
  // (R 0.6 ohm, k_t 0.036 N m/A) behind 33:1 -> 0.4 W per (N m)^2 of spool torque.
  double holding_loss_w_per_n_m2 = 0.4;
  double idle_w = 2.0;  // microcontroller, IMU, radio of one end cap (an estimate)
  double rate_hz = 1.0;
};

// Ranges from each end cap to fixed beacons (ultra-wideband: DecaWave DW1000, datasheet
// accuracy +-10 cm; its 15.65 ps timestamp is 4.7 mm of range).
struct BeaconRangeSpec {
  ChannelNoise noise{0.1, 0.0, 0.0, 0.0047};
  double rate_hz = 10.0;
  double max_range_m = 60.0;  // indoor line of sight at the DW1000's 6.8 Mb/s (an estimate)
};

// Which part of an end cap a fault hits. `imu` is all three of its sensors; tensionK and motorK
// are the transducer and the motor (encoder and torque) of the end cap's cable K.
enum class SensedPart {
  imu,
  accelerometer,
  gyroscope,
  magnetometer,
  tension0,
  tension1,
  motor0,
  motor1,
  contact
};
// dead: the firmware flags the part (its *_ok false) and reads 0. stuck: it repeats the value it
// read at from_s.
enum class FaultKind { dead, stuck };
struct SensorFault {
  std::size_t robot = 0;
  std::uint32_t end_cap = 0;
  SensedPart part = SensedPart::imu;
  FaultKind kind = FaultKind::dead;
  double from_s = 0.0;
};

struct SensorSpec {
  double rate_hz = 100.0;  // SUPERball's control/firmware rate
  // Each packet (an end cap's sample, battery or range report) is due latency_s after it is
  // measured; an assumption for the end caps' 2.4 GHz radios: 5 ms.
  double latency_s = 0.005;
  double drop_probability = 0.01;  // per packet, independent (an assumption: a busy lab's radio)
  std::uint64_t seed = 1;
  // Earth-like: the IGRF field at mid northern latitudes (Mountain View, CA, where SUPERball
  // was built: ~23 uT north, ~-43 uT down); the world's x taken as north.
  geometry::Vec3 magnetic_field_ut{20.0, 0.0, -44.0};
  ChannelNoise accelerometer = kMpu9150Accelerometer;
  ChannelNoise gyroscope = kMpu9150Gyroscope;
  ChannelNoise magnetometer = kAk8975Magnetometer;
  ChannelNoise tension = kLoadCell500N;
  ChannelNoise encoder = kMotorEncoder;
  ChannelNoise torque = kTorqueSensor;
  // Motor torque = tension * spool radius (the motor's reaction to its cable).
  double spool_radius_m = kSpoolRadius_m;
  ContactSwitchSpec contact;
  BatterySpec battery;
  std::vector<geometry::Vec3> beacons;  // fixed, in the world frame; none by default
  BeaconRangeSpec beacon_range;
  std::vector<SensorFault> faults;
};

// A spec with no noise, bias, quantisation, latency or drop-outs (tests, ground-truth runs).
SensorSpec ideal_sensor_spec();

}  // namespace icosa::sim::sensors
