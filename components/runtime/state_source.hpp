#pragma once

#include <optional>
#include <string>

namespace icosa::components::runtime {

// What a mission's controllers read on robot_state (a container file's `state:`, `icosa run
// --state`): the state estimators' estimate from the robots' sensors (the default: what a
// real robot can do), or the simulator's ground truth copied (to compare the two on one
// mission). State estimators read it; nothing else does.
enum class StateSource { estimated, ground_truth };

// "estimated" / "ground_truth".
const char* to_string(StateSource source);
// The source a name means; nothing for any other name.
std::optional<StateSource> state_source_named(const std::string& name);

}  // namespace icosa::components::runtime
