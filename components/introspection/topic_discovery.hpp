#pragma once

#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

namespace icosa::components::introspection {

// What discovery says about one topic on the domain.
struct DiscoveredTopic {
  std::string name;
  std::string type_name;
  int writers = 0;
  int readers = 0;
};

// A participant listener that keeps the writers and readers other
// participants announce, by topic (for `icosa topic list`).
class TopicDiscovery : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override;

  // Topics sorted by name.
  std::vector<DiscoveredTopic> topics() const;

 private:
  struct Endpoints {
    std::string type_name;
    std::set<std::string> writers;
    std::set<std::string> readers;
  };
  void update(const std::string& topic, const std::string& type, const std::string& guid,
              bool is_writer, bool present);

  mutable std::mutex mutex_;
  std::map<std::string, Endpoints> topics_;
};

}  // namespace icosa::components::introspection
