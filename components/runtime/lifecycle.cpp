#include "components/runtime/lifecycle.hpp"

namespace icosa::runtime {

std::string_view to_string(LifecycleState state) {
  switch (state) {
    case LifecycleState::unconfigured:
      return "unconfigured";
    case LifecycleState::inactive:
      return "inactive";
    case LifecycleState::active:
      return "active";
    case LifecycleState::finalized:
      return "finalized";
  }
  return "unknown";
}

}  // namespace icosa::runtime
