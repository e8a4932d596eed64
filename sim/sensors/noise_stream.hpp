#pragma once

#include <cstddef>
#include <cstdint>

// Seeded random streams for the sensor models, one per (seed, end cap, channel), so that adding
// a channel or an end cap never reshuffles another's draws. Self-contained (splitmix64 and
// Box-Muller), so the draws are the same bit for bit on every standard library.
namespace icosa::sim::sensors {

// splitmix64's finaliser (the same mix as coordination/experiments/run_seed.hpp's, which sim/
// cannot link: it sits below coordination/).
std::uint64_t splitmix64(std::uint64_t x);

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
