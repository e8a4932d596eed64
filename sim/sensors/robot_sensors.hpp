#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "sim/model/tensegrity_model.hpp"
#include "sim/sensors/end_cap_sample.hpp"
#include "sim/sensors/sensor_spec.hpp"

namespace icosa::sim::world {
class World;
}

namespace icosa::sim::sensors {

// The sensors of one robot of a world: their fixed mounting and configuration, and their
// mutable part (biases and their drift, stuck values, samples in flight, battery energy).
// Seeded: the same world, spec and seed give the same samples, bit for bit.
class RobotSensors {
 public:
  // `seed` is this robot's (robot_sensor_seed(spec.seed, robot) in noise_stream.hpp): every
  // channel's stream derives from it, the end cap and the channel. Throws
  // std::invalid_argument for a model whose nodes do not have four cables each.
  RobotSensors(const model::TensegrityModel& model, const SensorSpec& spec, std::uint64_t seed);
  ~RobotSensors();
  RobotSensors(RobotSensors&&) noexcept;
  RobotSensors& operator=(RobotSensors&&) noexcept;

  // Measures robot `robot` of `world` at the world's time (call it at every 1 / rate_hz of
  // sim time; the battery integrates between calls). Samples become due spec.latency_s later;
  // dropped ones never do. The spec's faults for `robot` apply.
  void measure(const world::World& world, std::size_t robot);
  // The samples due by `now_s`, oldest first, each once.
  std::vector<EndCapSample> take_end_caps(double now_s);
  std::vector<BatterySample> take_batteries(double now_s);
  std::vector<BeaconRangeSample> take_beacon_ranges(double now_s);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace icosa::sim::sensors
