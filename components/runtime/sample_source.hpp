#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace icosa::components::runtime {

// Which writer (of any process, any DDS vendor) wrote a sample: its 16-byte GUID. A
// component that must know whether a sample is its own, or that two writers publish one
// robot's state, compares these (Publisher::source(), and subscription callbacks that take
// a second argument).
struct SampleSource {
  std::array<std::uint8_t, 16> guid{};
  bool operator==(const SampleSource&) const = default;
  auto operator<=>(const SampleSource&) const = default;
  // "01.0f.a3...": the GUID in hex, for messages.
  std::string to_string() const;
};

}  // namespace icosa::components::runtime
