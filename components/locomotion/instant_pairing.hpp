#pragma once

#include <cstdint>
#include <optional>

#include "icosa/msg/robot_state.h"

// A controller that holds its motors where their encoders say needs the encoders of the
// instant it controls on, as the headless run reads them together. robot_state and
// muscle_state arrive on two topics in either order: this pairs a state with the muscle_state
// of its stamp. A robot that has never published muscle_state is controlled on its states
// as they come.
namespace icosa::components::locomotion {

class InstantPairing {
 public:
  // A state arrived: the state to control on now, or nullopt while it waits for its
  // instant's muscle_state (a newer state replaces a waiting one).
  std::optional<msg::RobotState> on_state(const msg::RobotState& state);
  // A muscle_state stamped `stamp_ns` arrived: the waiting state of that instant, if any.
  std::optional<msg::RobotState> on_muscles(std::int64_t stamp_ns);

 private:
  std::int64_t muscles_stamp_ns_ = -1;  // the newest muscle_state's (-1: none yet)
  std::optional<msg::RobotState> pending_;
};

}  // namespace icosa::components::locomotion
