#pragma once

#include <string_view>
#include <vector>

#include "components/runtime/qos_preset.hpp"
#include "components/runtime/topic_table.hpp"
#include "icosa/msg/all_types.h"

namespace icosa::components::runtime {

// A topic type as DDS knows it. Its Fast DDS support classes live in the runtime (topics.cpp),
// so this header and the component interface carry no Fast DDS type.
struct MessageType {
  std::string_view type_name;      // "icosa::msg::RobotState"
  bool has_robot_id;               // content filters by robot apply
  void* (*make_support)();         // a new eprosima::fastdds::dds::TopicDataType, as void*
  void (*register_type_object)();  // its XTypes type object (needed by content filters)
};

// Every topic type's MessageType (one specialization per line of the topic table).
template <class Message>
const MessageType& message_type();
#define ICOSA_DECLARE_MESSAGE_TYPE(topic, Type, idl_file, key, qos, rate, what) \
  template <>                                                                   \
  const MessageType& message_type<msg::Type>();
ICOSA_TOPIC_TABLE(ICOSA_DECLARE_MESSAGE_TYPE)
#undef ICOSA_DECLARE_MESSAGE_TYPE

// A topic: its name, its type (the template argument) and its QoS preset.
template <class Message>
struct TopicSpec {
  using MessageType = Message;
  std::string_view name;
  QosPreset qos;
};

// The icosa topics (topic_table.hpp). Robot data is one topic per kind, keyed by robot_id.
namespace topics {
#define ICOSA_TOPIC_SPEC(topic, Type, idl_file, key, qos, rate, what) \
  inline constexpr TopicSpec<msg::Type> topic{#topic, QosPreset::qos};
ICOSA_TOPIC_TABLE(ICOSA_TOPIC_SPEC)
#undef ICOSA_TOPIC_SPEC
}  // namespace topics

// Type-erased description of a topic, for tools that work by topic name.
struct TopicInfo {
  std::string_view name;
  std::string_view type_name;  // DDS type name, e.g. "icosa::msg::RobotState"
  const MessageType* type;     // its support classes (tools that read and write raw samples)
  QosPreset qos;
  bool has_robot_id;
  void (*register_type_object)();
  std::string_view key;          // "robot_id", "-" or the key fields in words
  std::string_view rate;         // who publishes it how often
  std::string_view description;  // what it carries
};

// Every topic above, in a stable order.
const std::vector<TopicInfo>& topic_catalog();
// nullptr when no topic has that name.
const TopicInfo* find_topic(std::string_view name);
// "clock, robot_state, ..." for error messages.
std::string known_topic_names();

}  // namespace icosa::components::runtime
