#pragma once

#include <array>
#include <cstdint>

#include "sim/geometry/icosahedron.hpp"
#include "sim/sensors/noise_stream.hpp"
#include "sim/sensors/sensor_spec.hpp"

namespace icosa::sim::sensors {

// round(value / quantum) * quantum; value itself when quantum is 0.
double quantise(double value, double quantum);

// One scalar channel's errors (ChannelNoise) over time, from its own stream: the bias is drawn
// at construction, then every read walks it by the time since the previous read, adds white
// noise and quantises.
class NoisyChannel {
 public:
  NoisyChannel() = default;
  NoisyChannel(const ChannelNoise& noise, std::uint64_t seed);
  double read(double truth, double dt_s);
  double bias() const { return bias_; }

 private:
  ChannelNoise noise_;
  NoiseStream stream_;
  double bias_ = 0.0;
};

// A three-axis channel: three independent axes, each with a stream of its own.
class NoisyVector {
 public:
  NoisyVector() = default;
  NoisyVector(const ChannelNoise& noise, std::uint64_t seed);
  geometry::Vec3 read(const geometry::Vec3& truth, double dt_s);

 private:
  std::array<NoisyChannel, 3> axes_;
};

}  // namespace icosa::sim::sensors
