#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "components/runtime/participant.hpp"

namespace icosa::components::introspection {

// One component of one process, as announced on component_status.
struct ComponentRecord {
  std::string node;  // "<host>/<pid>"
  std::string process_name;
  std::uint32_t pid = 0;
  std::string component;
  std::string type;
  std::string state;  // "active", "inactive", ...
  std::string level;  // "ok", "warning", "error"
  std::string message;
};

// Collects the announcements for at least `wait` (late-joiner delivery of the latched
// topic), then until every writer matched so far has delivered and none matched for 1 s
// (at most 5 s more), and returns the live components sorted by node and name.
std::vector<ComponentRecord> list_components(runtime::Participant& participant,
                                             std::chrono::milliseconds wait);

}  // namespace icosa::components::introspection
