#include "sim/sensors/noisy_channel.hpp"

#include <cmath>

namespace icosa::sim::sensors {

double quantise(double value, double quantum) {
  return quantum > 0.0 ? std::round(value / quantum) * quantum : value;
}

NoisyChannel::NoisyChannel(const ChannelNoise& noise, std::uint64_t seed)
    : noise_(noise), stream_(seed), bias_(noise.bias_sigma * stream_.gaussian()) {}

double NoisyChannel::read(double truth, double dt_s) {
  // Both draws every read, whatever the sigmas: a stream's n-th value is always the same use.
  const double walk = stream_.gaussian();
  const double white = stream_.gaussian();
  if (dt_s > 0.0) bias_ += noise_.bias_drift_sigma * std::sqrt(dt_s) * walk;
  return quantise(truth + bias_ + noise_.white_sigma * white, noise_.quantum);
}

NoisyVector::NoisyVector(const ChannelNoise& noise, std::uint64_t seed)
    : axes_{NoisyChannel(noise, splitmix64(seed)), NoisyChannel(noise, splitmix64(seed + 1)),
            NoisyChannel(noise, splitmix64(seed + 2))} {}

geometry::Vec3 NoisyVector::read(const geometry::Vec3& truth, double dt_s) {
  return {axes_[0].read(truth.x, dt_s), axes_[1].read(truth.y, dt_s), axes_[2].read(truth.z, dt_s)};
}

}  // namespace icosa::sim::sensors
