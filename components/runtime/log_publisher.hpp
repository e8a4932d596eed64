#pragma once

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <mutex>
#include <string>

#include "components/runtime/clock.hpp"
#include "components/runtime/log_level.hpp"

namespace icosa::components::runtime {

class Participant;

// Publishes this process's components' log lines on the topic `log` (one writer per
// process; see Component::log). Asynchronous, like the status writer: components log from
// their callbacks, and a write delivered in the caller's thread could wait on a DDS lock
// held by a thread that is delivering to that very component.
class LogPublisher {
 public:
  explicit LogPublisher(Participant& participant);
  ~LogPublisher();
  LogPublisher(const LogPublisher&) = delete;
  LogPublisher& operator=(const LogPublisher&) = delete;

  void publish(LogLevel level, const std::string& component_name, const std::string& text,
               Timestamp stamp);

 private:
  Participant& participant_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::mutex mutex_;
};

}  // namespace icosa::components::runtime
