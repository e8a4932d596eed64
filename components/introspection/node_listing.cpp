#include "components/introspection/node_listing.hpp"
#include "components/runtime/dds_qos.hpp"

#include <algorithm>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <map>
#include <thread>
#include <tuple>

namespace icosa::introspection {
namespace dds = eprosima::fastdds::dds;

namespace {

std::string state_name(msg::LifecycleState state) {
  switch (state) {
    case msg::LifecycleState::UNCONFIGURED:
      return "unconfigured";
    case msg::LifecycleState::INACTIVE:
      return "inactive";
    case msg::LifecycleState::ACTIVE:
      return "active";
    case msg::LifecycleState::FINALIZED:
      return "finalized";
  }
  return "unknown";
}

const char* level_name(msg::StatusLevel level) {
  switch (level) {
    case msg::StatusLevel::STATUS_OK:
      return "ok";
    case msg::StatusLevel::STATUS_WARNING:
      return "warning";
    case msg::StatusLevel::STATUS_ERROR:
      return "error";
  }
  return "?";
}

}  // namespace

std::vector<ComponentRecord> list_components(runtime::Participant& participant,
                                             std::chrono::milliseconds wait) {
  const auto& spec = runtime::topics::component_status;
  dds::DataReader* reader = participant.subscriber()->create_datareader(
      participant.topic(spec), runtime::reader_qos(spec.qos));
  if (reader == nullptr) throw std::runtime_error("cannot create a component_status reader");
  std::this_thread::sleep_for(wait);

  // Latest announcement per instance (node, component) that is still alive.
  // Disposals carry no data, so they are matched by instance handle.
  std::map<eprosima::fastrtps::rtps::InstanceHandle_t, ComponentRecord> latest;
  msg::ComponentStatus status;
  dds::SampleInfo info;
  while (reader->take_next_sample(&status, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data || info.instance_state != dds::ALIVE_INSTANCE_STATE ||
        status.state() == msg::LifecycleState::FINALIZED) {
      latest.erase(info.instance_handle);
      continue;
    }
    latest[info.instance_handle] = ComponentRecord{status.node().to_string(),
                                                   status.process_name().to_string(),
                                                   status.pid(),
                                                   status.component_name().to_string(),
                                                   status.component_type().to_string(),
                                                   state_name(status.state()),
                                                   level_name(status.level()),
                                                   status.message().to_string()};
  }
  participant.subscriber()->delete_datareader(reader);

  std::vector<ComponentRecord> records;
  for (auto& [handle, record] : latest) records.push_back(std::move(record));
  std::sort(records.begin(), records.end(), [](const auto& a, const auto& b) {
    return std::tie(a.node, a.component) < std::tie(b.node, b.component);
  });
  return records;
}

}  // namespace icosa::introspection
