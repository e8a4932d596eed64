#include "components/runtime/topics.hpp"

#include <string>

namespace icosa::runtime {
namespace {

template <class Message>
TopicInfo describe(const TopicSpec<Message>& spec) {
  using Traits = MessageTraits<Message>;
  static typename Traits::PubSubType support;
  return TopicInfo{spec.name, support.getName(), spec.qos, Traits::has_robot_id,
                   &Traits::register_type_object};
}

}  // namespace

const std::vector<TopicInfo>& topic_catalog() {
  static const std::vector<TopicInfo> catalog{
      describe(topics::clock),         describe(topics::robot_state),
      describe(topics::muscle_state),  describe(topics::muscle_command),
      describe(topics::goal),          describe(topics::path),
      describe(topics::poi_set),       describe(topics::task_assignment),
      describe(topics::mission_score), describe(topics::component_status),
      describe(topics::log),
  };
  return catalog;
}

const TopicInfo* find_topic(std::string_view name) {
  for (const auto& info : topic_catalog()) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

std::string known_topic_names() {
  std::string names;
  for (const auto& info : topic_catalog()) {
    names += (names.empty() ? "" : ", ") + std::string(info.name);
  }
  return names;
}

}  // namespace icosa::runtime
