#include "components/world/world_sensors.hpp"

#include <algorithm>
#include <cmath>

#include "components/sensing/sensor_messages.hpp"
#include "sim/sensors/noise_stream.hpp"
#include "sim/world/world.hpp"

namespace icosa::components::world {

WorldSensors::WorldSensors(const sim::world::World& world, const sim::sensors::SensorSpec& spec,
                           std::vector<std::uint32_t> robot_ids,
                           std::vector<std::size_t> file_indices)
    : robot_ids_(std::move(robot_ids)) {
  every_steps_ = std::max(1L, std::lround(1.0 / (spec.rate_hz * world.spec().step_s)));
  for (std::size_t r = 0; r < world.robot_count(); ++r) {
    const std::uint64_t seed = sim::sensors::robot_sensor_seed(spec.seed, file_indices.at(r));
    robots_.emplace_back(world.spec().robots[r].model, spec, seed);
  }
}

void WorldSensors::measure_and_publish(const sim::world::World& world, SensorPublishers& out) {
  const double now_s = world.time_s();
  for (std::size_t r = 0; r < robots_.size(); ++r) {
    robots_[r].measure(world, r);
    for (const auto& sample : robots_[r].take_end_caps(now_s)) {
      out.end_caps.publish(sensing::end_cap_message(robot_ids_[r], sample));
    }
    for (const auto& sample : robots_[r].take_batteries(now_s)) {
      out.batteries.publish(sensing::battery_message(robot_ids_[r], sample));
    }
    for (const auto& sample : robots_[r].take_beacon_ranges(now_s)) {
      out.beacons.publish(sensing::beacon_message(robot_ids_[r], sample));
    }
  }
}

}  // namespace icosa::components::world
