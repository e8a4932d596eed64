#pragma once

#include <cstdint>

#include "icosa/msg/all_types.h"
#include "sim/sensors/end_cap_sample.hpp"

// The sensor topics' samples and the sensor models' plain values, field for field: the world
// publishes what sim/sensors measures, the state estimator reads it back.
namespace icosa::components::sensing {

msg::EndCapSensors end_cap_message(std::uint32_t robot_id, const sim::sensors::EndCapSample& s);
sim::sensors::EndCapSample end_cap_sample(const msg::EndCapSensors& message);
msg::BatteryState battery_message(std::uint32_t robot_id, const sim::sensors::BatterySample& s);
msg::BeaconRanges beacon_message(std::uint32_t robot_id,
                                 const sim::sensors::BeaconRangeSample& sample);
sim::sensors::BeaconRangeSample beacon_sample(const msg::BeaconRanges& message);

}  // namespace icosa::components::sensing
