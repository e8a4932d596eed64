#include "components/runtime/log_publisher.hpp"

#include "components/runtime/message_enums.hpp"
#include "components/runtime/message_time.hpp"
#include "components/runtime/participant.hpp"
#include "sim/config/enum_names.hpp"

namespace icosa::components::runtime {
namespace {

constexpr sim::config::EnumNames<LogLevel, 4> kLevelNames{"log level",
                                                          {{LogLevel::debug, "debug"},
                                                           {LogLevel::info, "info"},
                                                           {LogLevel::warning, "warning"},
                                                           {LogLevel::error, "error"}}};

}  // namespace

std::string_view to_string(LogLevel level) { return kLevelNames.name_of(level, "info"); }

std::optional<LogLevel> log_level_from(std::string_view name) { return kLevelNames.find(name); }

std::vector<std::string> log_level_names() {
  std::vector<std::string> names;
  for (const auto& entry : kLevelNames.entries()) names.emplace_back(entry.name);
  return names;
}

LogPublisher::LogPublisher(Participant& participant)
    : participant_(participant),
      writer_(participant.create_async_writer(participant.topic(topics::log), topics::log.qos)) {}

LogPublisher::~LogPublisher() { participant_.publisher()->delete_datawriter(writer_); }

void LogPublisher::publish(LogLevel level, const std::string& component_name,
                           const std::string& text, Timestamp stamp) {
  msg::LogEntry entry;
  entry.stamp(to_message_time(stamp));
  entry.level(to_message(level));
  entry.node(participant_.node_id());
  entry.component_name(component_name.substr(0, 128));
  entry.text(text.substr(0, 1024));
  std::lock_guard lock(mutex_);
  writer_->write(&entry);
}

}  // namespace icosa::components::runtime
