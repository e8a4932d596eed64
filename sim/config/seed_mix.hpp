#pragma once

#include <cstdint>

namespace icosa::sim::config {

// splitmix64's finaliser: a well-mixed 64-bit value of x. Every seed icosa derives (runs of an
// experiment, episodes, sensor channels) is mixed by this one function, so a seed means the
// same on every machine and build. Here, at the bottom of the layers, so sim/ and
// coordination/ share it.
inline std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace icosa::sim::config
