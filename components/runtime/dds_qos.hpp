#pragma once

// The Fast DDS QoS of each preset (the runtime's and tools' side; components name presets).

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "components/runtime/qos_preset.hpp"

namespace icosa::components::runtime {

eprosima::fastdds::dds::DataWriterQos writer_qos(QosPreset preset);
eprosima::fastdds::dds::DataReaderQos reader_qos(QosPreset preset);

}  // namespace icosa::components::runtime
