#include "components/introspection/topic_discovery.hpp"

#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>
#include <sstream>

namespace icosa::components::introspection {
namespace rtps = eprosima::fastrtps::rtps;

namespace {

template <class Guid>
std::string guid_text(const Guid& guid) {
  std::ostringstream text;
  text << guid;
  return text.str();
}

}  // namespace

void TopicDiscovery::on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                            rtps::WriterDiscoveryInfo&& info) {
  const bool present = info.status == rtps::WriterDiscoveryInfo::DISCOVERED_WRITER ||
                       info.status == rtps::WriterDiscoveryInfo::CHANGED_QOS_WRITER;
  update(info.info.topicName().to_string(), info.info.typeName().to_string(),
         guid_text(info.info.guid()), true, present);
}

void TopicDiscovery::on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                             rtps::ReaderDiscoveryInfo&& info) {
  const bool present = info.status == rtps::ReaderDiscoveryInfo::DISCOVERED_READER ||
                       info.status == rtps::ReaderDiscoveryInfo::CHANGED_QOS_READER;
  update(info.info.topicName().to_string(), info.info.typeName().to_string(),
         guid_text(info.info.guid()), false, present);
}

void TopicDiscovery::update(const std::string& topic, const std::string& type,
                            const std::string& guid, bool is_writer, bool present) {
  std::lock_guard lock(mutex_);
  Endpoints& endpoints = topics_[topic];
  endpoints.type_name = type;
  auto& set = is_writer ? endpoints.writers : endpoints.readers;
  if (present) {
    set.insert(guid);
  } else {
    set.erase(guid);
  }
}

std::vector<DiscoveredTopic> TopicDiscovery::topics() const {
  std::lock_guard lock(mutex_);
  std::vector<DiscoveredTopic> out;
  for (const auto& [name, endpoints] : topics_) {
    if (endpoints.writers.empty() && endpoints.readers.empty()) continue;
    out.push_back(DiscoveredTopic{name, endpoints.type_name,
                                  static_cast<int>(endpoints.writers.size()),
                                  static_cast<int>(endpoints.readers.size())});
  }
  return out;
}

}  // namespace icosa::components::introspection
