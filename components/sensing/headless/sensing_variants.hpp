#pragma once

#include <string>
#include <vector>

#include "sim/sensors/sensor_spec.hpp"

namespace icosa::components::sensing::headless {

// One way a flop-and-roll robot senses itself in a trial (docs/results.md, "Sensing").
struct SensingVariant {
  std::string name;
  bool truth = false;  // the world's truth (no sensors, no estimator): the reference
  // The truth as late as the sensors' packets (SampledTruthSenses): a perfect estimator.
  bool sampled_truth = false;
  sim::sensors::SensorSpec measured;  // what the world's sensors do
  sim::sensors::SensorSpec expected;  // what the estimator is told (beacons, rate, field)
  bool use_contact_switches = true;
};

// The variants of the figures, on the default sensors (sensor_spec.hpp):
//   truth, truth_sampled (the truth when the end caps sample it, as late as their packets),
//   estimated, no_switches (IMUs and tensions only), beacons (eight on a 30 m ring),
//   imu_dead (end cap 0's IMU from 5 s), switch_stuck (end cap 1's switch from 5 s),
//   drops (10 % of packets lost), beacon_lost (the ring, beacon 0 never answers).
std::vector<SensingVariant> sensing_variants();
// Those named (all when `names` is empty); throws std::invalid_argument naming an unknown one.
std::vector<SensingVariant> sensing_variants_named(const std::vector<std::string>& names);
// Eight beacons 2 m up on a ring of `radius_m` around `centre` (x, y).
std::vector<sim::geometry::Vec3> beacon_ring(double centre_x_m, double centre_y_m, double radius_m);

}  // namespace icosa::components::sensing::headless
