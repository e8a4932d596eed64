#pragma once

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <mutex>
#include <string>

#include "components/runtime/lifecycle.hpp"
#include "components/runtime/status_level.hpp"

namespace icosa::components::runtime {

class Participant;

// Announces every hosted component and its lifecycle state on the latched
// topic component_status, keyed by (node, component), so `icosa node list`
// can list processes and components, late joiners included. A finalized
// component's instance is disposed, so it drops out of the listing.
class StatusAnnouncer {
 public:
  explicit StatusAnnouncer(Participant& participant);
  ~StatusAnnouncer();

  void announce(const std::string& component_name, const std::string& component_type,
                LifecycleState state, StatusLevel level = StatusLevel::ok,
                const std::string& message = "");

 private:
  Participant& participant_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
  std::string process_name_;
  std::mutex mutex_;
};

}  // namespace icosa::components::runtime
