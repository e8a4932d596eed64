#include "sim/sensors/sensor_faults.hpp"

namespace icosa::sim::sensors {

ActiveFaults active_faults(const std::vector<SensorFault>& faults, std::size_t robot,
                           std::uint32_t end_cap, double time_s) {
  ActiveFaults active;
  const auto mark = [&](SensedPart part, FaultKind kind) {
    auto& slot = active[static_cast<std::size_t>(part)];
    if (!slot || kind == FaultKind::dead) slot = kind;
  };
  for (const SensorFault& fault : faults) {
    if (fault.robot != robot || fault.end_cap != end_cap || time_s < fault.from_s) continue;
    if (fault.part == SensedPart::imu) {
      for (SensedPart p :
           {SensedPart::accelerometer, SensedPart::gyroscope, SensedPart::magnetometer}) {
        mark(p, fault.kind);
      }
    } else {
      mark(fault.part, fault.kind);
    }
  }
  return active;
}

}  // namespace icosa::sim::sensors
