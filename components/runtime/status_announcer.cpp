#include "components/runtime/status_announcer.hpp"

#include <unistd.h>

#include <fstream>
#include <stdexcept>

#include "components/runtime/message_enums.hpp"
#include "components/runtime/message_time.hpp"
#include "components/runtime/participant.hpp"

namespace icosa::components::runtime {
namespace {

std::string current_process_name() {
  std::ifstream comm("/proc/self/comm");
  std::string name;
  std::getline(comm, name);
  return name.empty() ? "unknown" : name;
}

}  // namespace

StatusAnnouncer::StatusAnnouncer(Participant& participant)
    : participant_(participant), process_name_(current_process_name()) {
  // Asynchronous: announce() is called from component callbacks (report()).
  writer_ = participant_.create_async_writer(participant_.topic(topics::component_status),
                                             topics::component_status.qos);
}

StatusAnnouncer::~StatusAnnouncer() { participant_.publisher()->delete_datawriter(writer_); }

void StatusAnnouncer::announce(const std::string& component_name, const std::string& component_type,
                               LifecycleState state, StatusLevel level,
                               const std::string& message) {
  msg::ComponentStatus status;
  status.node(participant_.node_id());
  status.component_name(component_name);
  status.component_type(component_type);
  status.process_name(process_name_);
  status.pid(static_cast<uint32_t>(getpid()));
  status.state(to_message(state));
  status.stamp(to_message_time(WallClock().now()));
  status.level(to_message(level));
  status.message(message.substr(0, 512));
  std::lock_guard lock(mutex_);
  writer_->write(&status);
  if (state == LifecycleState::finalized)
    writer_->dispose(&status, eprosima::fastrtps::rtps::c_InstanceHandle_Unknown);
}

}  // namespace icosa::components::runtime
