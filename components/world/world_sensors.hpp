#pragma once

#include <cstdint>
#include <vector>

#include "components/runtime/publisher.hpp"
#include "icosa/msg/all_types.h"
#include "sim/sensors/robot_sensors.hpp"

namespace icosa::sim::world {
class World;
}

namespace icosa::components::world {

// The world's topics that a real SUPERball publishes too: its end caps' samples, batteries
// and beacon ranges.
struct SensorPublishers {
  runtime::Publisher<msg::EndCapSensors> end_caps;
  runtime::Publisher<msg::BatteryState> batteries;
  runtime::Publisher<msg::BeaconRanges> beacons;
};

// The end-cap sensors of a world component's robots (sim/sensors): measured every
// 1 / spec.rate_hz of sim time, each sample published when it is due (spec.latency_s after
// it was measured; dropped ones never). Robot r (of the world) draws its noise from the
// stream of seed spec.seed and its index, so a world split over processes measures each robot
// as the whole world would.
class WorldSensors {
 public:
  WorldSensors() = default;
  WorldSensors(const sim::world::World& world, const sim::sensors::SensorSpec& spec,
               std::vector<std::uint32_t> robot_ids, std::vector<std::size_t> file_indices);

  bool enabled() const { return !robots_.empty(); }
  // Whether the sensors measure once `taken` world steps are done.
  bool due(long taken) const { return enabled() && taken % every_steps_ == 0; }
  // Measures every robot now and publishes what is due.
  void measure_and_publish(const sim::world::World& world, SensorPublishers& out);

 private:
  std::vector<sim::sensors::RobotSensors> robots_;
  std::vector<std::uint32_t> robot_ids_;
  long every_steps_ = 1;
};

}  // namespace icosa::components::world
