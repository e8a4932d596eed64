#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace icosa::components::runtime {

// The lifecycle of a component:
//   unconfigured --configure--> inactive --activate--> active
//   active --deactivate--> inactive;  any --shutdown--> finalized
// Only an active component publishes and runs callbacks.
enum class LifecycleState { unconfigured, inactive, active, finalized };

std::string_view to_string(LifecycleState state);

// A transition asked for in a state that does not allow it.
class LifecycleError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace icosa::components::runtime
