#include "components/runtime/topics.hpp"

#include "components/runtime/message_traits.hpp"

#include <string>

namespace icosa::components::runtime {
namespace {

template <class Message>
MessageType make_message_type() {
  using Traits = MessageTraits<Message>;
  static const std::string name = typename Traits::PubSubType().getName();
  return MessageType{name, Traits::has_robot_id,
                     []() -> void* {
                       return static_cast<eprosima::fastdds::dds::TopicDataType*>(
                           new typename Traits::PubSubType());
                     },
                     &Traits::register_type_object};
}

template <class Message>
TopicInfo describe(const TopicSpec<Message>& spec, std::string_view key, std::string_view rate,
                   std::string_view description) {
  using Traits = MessageTraits<Message>;
  static typename Traits::PubSubType support;
  return TopicInfo{spec.name,
                   support.getName(),
                   &message_type<Message>(),
                   spec.qos,
                   Traits::has_robot_id,
                   &Traits::register_type_object,
                   key,
                   rate,
                   description};
}

}  // namespace

#define ICOSA_DEFINE_MESSAGE_TYPE(topic, Type, idl_file, key, qos, rate, what) \
  template <>                                                                  \
  const MessageType& message_type<msg::Type>() {                               \
    static const MessageType type = make_message_type<msg::Type>();            \
    return type;                                                               \
  }
ICOSA_TOPIC_TABLE(ICOSA_DEFINE_MESSAGE_TYPE)
#undef ICOSA_DEFINE_MESSAGE_TYPE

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

}  // namespace icosa::components::runtime
