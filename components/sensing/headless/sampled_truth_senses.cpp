#include "components/sensing/headless/sampled_truth_senses.hpp"

#include <algorithm>
#include <cmath>

#include "coordination/locomotion/flop_roll/flop_roll_playback.hpp"
#include "sim/world/world.hpp"

namespace icosa::components::sensing::headless {

SampledTruthSenses::SampledTruthSenses(const sim::world::World& world, double rate_hz,
                                       double latency_s)
    : every_steps_(std::max(1L, std::lround(1.0 / (rate_hz * world.spec().step_s)))),
      latency_s_(latency_s) {}

void SampledTruthSenses::observe(const sim::world::World& world, long steps_done) {
  if (steps_done % every_steps_ != 0) return;
  const sim::world::RobotReading reading = world.read(0);
  pending_.push_back({reading.time_s, coordination::locomotion::flop_roll::sensing_of(reading)});
}

coordination::locomotion::flop_roll::FlopRollSensing SampledTruthSenses::sense(
    const sim::world::ControlInstant& now) {
  // The same rounding margin as the sensors' packets: one due exactly now has arrived.
  while (!pending_.empty() && pending_.front().time_s + latency_s_ <= now.time_s() + 1e-9) {
    arrived_ = std::move(pending_.front().sensing);
    pending_.pop_front();
  }
  return arrived_;
}

}  // namespace icosa::components::sensing::headless
