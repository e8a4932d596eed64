#pragma once

#include <string_view>
#include <vector>

#include "components/runtime/message_traits.hpp"
#include "components/runtime/qos_preset.hpp"

namespace icosa::runtime {

// A topic: its name, its type (the template argument) and its QoS preset.
template <class Message>
struct TopicSpec {
  using MessageType = Message;
  std::string_view name;
  QosPreset qos;
};

// The icosa topics. Robot data is one topic per kind, keyed by robot_id.
namespace topics {
inline constexpr TopicSpec<msg::Clock> clock{"clock", QosPreset::sensor_data};
inline constexpr TopicSpec<msg::RobotState> robot_state{"robot_state", QosPreset::sensor_data};
inline constexpr TopicSpec<msg::MuscleState> muscle_state{"muscle_state", QosPreset::sensor_data};
inline constexpr TopicSpec<msg::MuscleCommand> muscle_command{"muscle_command", QosPreset::command};
inline constexpr TopicSpec<msg::Goal> goal{"goal", QosPreset::command};
inline constexpr TopicSpec<msg::Path> path{"path", QosPreset::command};
inline constexpr TopicSpec<msg::PoiSet> poi_set{"poi_set", QosPreset::latched};
inline constexpr TopicSpec<msg::TaskAssignment> task_assignment{"task_assignment",
                                                                QosPreset::command};
inline constexpr TopicSpec<msg::MissionScore> mission_score{"mission_score", QosPreset::command};
inline constexpr TopicSpec<msg::ComponentStatus> component_status{"component_status",
                                                                  QosPreset::latched};
inline constexpr TopicSpec<msg::LogEntry> log{"log", QosPreset::log};
}  // namespace topics

// Type-erased description of a topic, for tools that work by topic name.
struct TopicInfo {
  std::string_view name;
  std::string_view type_name;  // DDS type name, e.g. "icosa::msg::RobotState"
  QosPreset qos;
  bool has_robot_id;
  void (*register_type_object)();
};

// Every topic above, in a stable order.
const std::vector<TopicInfo>& topic_catalog();
// nullptr when no topic has that name.
const TopicInfo* find_topic(std::string_view name);
// "clock, robot_state, ..." for error messages.
std::string known_topic_names();

}  // namespace icosa::runtime
