#include "components/runtime/topics.hpp"

#include <string>

namespace icosa::runtime {
namespace {

template <class Message>
TopicInfo describe(const TopicSpec<Message>& spec, std::string_view key, std::string_view rate,
                   std::string_view description) {
  using Traits = MessageTraits<Message>;
  static typename Traits::PubSubType support;
  return TopicInfo{spec.name,
                   support.getName(),
                   spec.qos,
                   Traits::has_robot_id,
                   &Traits::register_type_object,
                   key,
                   rate,
                   description};
}

}  // namespace

const std::vector<TopicInfo>& topic_catalog() {
#define ICOSA_DESCRIBE(topic, Type, idl_file, key, qos, rate, what) \
  describe(topics::topic, key, rate, what),
  static const std::vector<TopicInfo> catalog{ICOSA_TOPIC_TABLE(ICOSA_DESCRIBE)};
#undef ICOSA_DESCRIBE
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
