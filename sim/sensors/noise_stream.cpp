#include "sim/sensors/noise_stream.hpp"

#include <cmath>
#include <cstddef>

namespace icosa::sim::sensors {

std::uint64_t channel_seed(std::uint64_t seed, std::uint64_t end_cap, std::uint64_t channel) {
  return splitmix64(splitmix64(splitmix64(seed) ^ end_cap) ^ channel);
}

std::uint64_t robot_sensor_seed(std::uint64_t seed, std::size_t robot) {
  return splitmix64(seed ^ (0x5E45u + static_cast<std::uint64_t>(robot) * 0x100000001B3ull));
}

double NoiseStream::uniform() {
  // splitmix64 as a generator: the mix of a Weyl sequence
  const std::uint64_t bits = splitmix64(state_);
  state_ += 0x9E3779B97F4A7C15ull;
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

double NoiseStream::gaussian() {
  const double u1 = 1.0 - uniform();  // (0, 1]: log stays finite
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
}

}  // namespace icosa::sim::sensors
