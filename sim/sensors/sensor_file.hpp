#pragma once

#include <filesystem>

#include "sim/config/yaml_field.hpp"
#include "sim/sensors/sensor_spec.hpp"

// The `sensors:` mapping of a world file (sim/world/world_file.hpp reads the rest of the file
// and lets this key through: sim/sensors builds on sim/world, never the reverse). Every key is
// optional (unknown keys are errors); an absent one keeps sensor_spec.hpp's default:
//   sensors:
//     rate_hz: 100                # measure() period (informative: the caller calls it)
//     latency_s: 0.005            # every packet is due this long after it is measured
//     drop_probability: 0.01      # per packet, independent
//     seed: 1
//     magnetic_field_ut: [20, 0, -44]   # world frame, microtesla
//     accelerometer: {white_sigma, bias_sigma, bias_drift_sigma, quantum}   # m/s^2
//     gyroscope: {...}            # rad/s
//     magnetometer: {...}         # uT
//     tension: {...}              # N
//     encoder: {...}              # m (the rest length)
//     torque: {...}               # N m
//     spool_radius_m: 0.012
//     contact: {threshold_n: 5}
//     battery: {capacity_wh: 70, drive_efficiency: 0.6, holding_loss_w_per_n_m2: 0.4,
//               idle_w: 2, rate_hz: 1}
//     beacons: [[x, y, z], ...]   # world frame, m; none by default
//     beacon_range: {white_sigma, bias_sigma, bias_drift_sigma, quantum, rate_hz, max_range_m}
//     faults:
//       - {robot: 0, end_cap: 3, sensor: imu, kind: dead, from_s: 10}
//     #   sensor: imu | accelerometer | gyroscope | magnetometer | tension0 | tension1 |
//     #           motor0 | motor1 | contact;  kind: dead | stuck
// Every problem is a config::ConfigError naming file, line and field.
namespace icosa::sim::sensors {

// The spec in `sensors` (the defaults when it is absent or null).
SensorSpec read_sensor_spec(const config::YamlField& sensors);
// The `sensors:` of a world file.
SensorSpec load_sensor_spec(const std::filesystem::path& world_file);

}  // namespace icosa::sim::sensors
