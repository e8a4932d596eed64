#include "components/runtime/lifecycle.hpp"

#include "sim/config/enum_names.hpp"

namespace icosa::components::runtime {

namespace {

constexpr sim::config::EnumNames<LifecycleState, 4> kStateNames{
    "lifecycle state",
    {{LifecycleState::unconfigured, "unconfigured"},
     {LifecycleState::inactive, "inactive"},
     {LifecycleState::active, "active"},
     {LifecycleState::finalized, "finalized"}}};

}  // namespace

std::string_view to_string(LifecycleState state) { return kStateNames.name_of(state, "unknown"); }

}  // namespace icosa::components::runtime
