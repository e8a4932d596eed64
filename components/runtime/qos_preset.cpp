#include "components/runtime/qos_preset.hpp"

#include "components/runtime/dds_qos.hpp"
#include "sim/config/enum_names.hpp"

namespace icosa::components::runtime {
namespace dds = eprosima::fastdds::dds;
namespace {

constexpr sim::config::EnumNames<QosPreset, 4> kPresetNames{
    "QoS preset",
    {{QosPreset::sensor_data, "sensor_data"},
     {QosPreset::command, "command"},
     {QosPreset::latched, "latched"},
     {QosPreset::log, "log"}}};

// Fast DDS reads a resource limit of 0 or less as "no limit".
constexpr int32_t kUnlimitedResources = 0;

struct PresetPolicies {
  dds::ReliabilityQosPolicyKind reliability;
  dds::DurabilityQosPolicyKind durability;
  int32_t depth;
};

PresetPolicies policies(QosPreset preset) {
  switch (preset) {
    case QosPreset::sensor_data:
      return {dds::BEST_EFFORT_RELIABILITY_QOS, dds::VOLATILE_DURABILITY_QOS, 5};
    case QosPreset::command:
      return {dds::RELIABLE_RELIABILITY_QOS, dds::VOLATILE_DURABILITY_QOS, 10};
    case QosPreset::latched:
      return {dds::RELIABLE_RELIABILITY_QOS, dds::TRANSIENT_LOCAL_DURABILITY_QOS, 1};
    case QosPreset::log:
      return {dds::RELIABLE_RELIABILITY_QOS, dds::VOLATILE_DURABILITY_QOS, 100};
  }
  return {dds::RELIABLE_RELIABILITY_QOS, dds::VOLATILE_DURABILITY_QOS, 10};
}

template <class Qos>
Qos apply(Qos qos, QosPreset preset) {
  const PresetPolicies p = policies(preset);
  qos.reliability().kind = p.reliability;
  qos.durability().kind = p.durability;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = p.depth;
  // Fast DDS keeps at most 10 instances per writer and reader by default: on a topic keyed by
  // robot_id, writes for an 11th robot fail and a reader drops its samples. A mission's robot
  // count is open, so instances are not limited; the depth bounds the samples of each.
  qos.resource_limits().max_instances = kUnlimitedResources;
  qos.resource_limits().max_samples = kUnlimitedResources;
  qos.resource_limits().max_samples_per_instance = p.depth;
  return qos;
}

}  // namespace

std::string_view to_string(QosPreset preset) { return kPresetNames.name_of(preset, "unknown"); }

QosDescription describe(QosPreset preset) {
  const PresetPolicies p = policies(preset);
  return {p.reliability == dds::RELIABLE_RELIABILITY_QOS ? "reliable" : "best effort",
          p.durability == dds::TRANSIENT_LOCAL_DURABILITY_QOS ? "transient local" : "volatile",
          "keep last " + std::to_string(p.depth)};
}

dds::DataWriterQos writer_qos(QosPreset preset) {
  return apply(dds::DataWriterQos(dds::DATAWRITER_QOS_DEFAULT), preset);
}

dds::DataReaderQos reader_qos(QosPreset preset) {
  return apply(dds::DataReaderQos(dds::DATAREADER_QOS_DEFAULT), preset);
}

}  // namespace icosa::components::runtime
