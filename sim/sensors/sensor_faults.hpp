#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "sim/sensors/sensor_spec.hpp"

namespace icosa::sim::sensors {

inline constexpr std::size_t kSensedParts = 9;  // SensedPart's values

// Per SensedPart (by its value), the fault it has at `time_s` on this end cap, if any: `imu`
// counts for its three sensors, and dead wins over stuck. The `imu` entry itself is unused.
using ActiveFaults = std::array<std::optional<FaultKind>, kSensedParts>;
ActiveFaults active_faults(const std::vector<SensorFault>& faults, std::size_t robot,
                           std::uint32_t end_cap, double time_s);

inline const std::optional<FaultKind>& fault_of(const ActiveFaults& faults, SensedPart part) {
  return faults[static_cast<std::size_t>(part)];
}

// A channel under a fault: the fresh value without one, the value held since the fault began
// when stuck (held is filled at its first read), `dead` when dead. `ok` turns false when dead.
template <class T>
T faulted(const std::optional<FaultKind>& fault, const T& fresh, std::optional<T>& held,
          const T& dead, bool& ok) {
  if (!fault) return fresh;
  if (*fault == FaultKind::dead) {
    ok = false;
    return dead;
  }
  if (!held) held = fresh;
  return *held;
}

}  // namespace icosa::sim::sensors
