#pragma once

#include <cstddef>
#include <cstdint>

#include "sim/config/seed_mix.hpp"

// Seeded random streams for the sensor models, one per (seed, end cap, channel), so that adding
// a channel or an end cap never reshuffles another's draws. Self-contained (sim/config's splitmix64
// and Box-Muller), so the draws are the same bit for bit on every standard library.
namespace icosa::sim::sensors {

using config::splitmix64;

// The seed of one channel's stream.
std::uint64_t channel_seed(std::uint64_t seed, std::uint64_t end_cap, std::uint64_t channel);

// The seed of robot `robot`'s sensors in a world whose sensors have seed `seed`.
std::uint64_t robot_sensor_seed(std::uint64_t seed, std::size_t robot);

class NoiseStream {
 public:
  explicit NoiseStream(std::uint64_t seed = 0) : state_(seed) {}
  // Uniform in [0, 1), 53 bits.
  double uniform();
  // Standard normal (Box-Muller, one value per call: no cached second value to carry).
  double gaussian();

 private:
  std::uint64_t state_;
};

}  // namespace icosa::sim::sensors
