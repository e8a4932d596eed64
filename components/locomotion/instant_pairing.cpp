#include "components/locomotion/instant_pairing.hpp"

#include "components/runtime/message_time.hpp"

namespace icosa::components::locomotion {
namespace {

std::int64_t stamp_ns_of(const msg::RobotState& state) {
  return runtime::from_message_time(state.stamp()).count();
}

}  // namespace

std::optional<msg::RobotState> InstantPairing::on_state(const msg::RobotState& state) {
  if (muscles_stamp_ns_ >= 0 && stamp_ns_of(state) != muscles_stamp_ns_) {
    pending_ = state;
    return std::nullopt;
  }
  return state;
}

std::optional<msg::RobotState> InstantPairing::on_muscles(std::int64_t stamp_ns) {
  muscles_stamp_ns_ = stamp_ns;
  if (!pending_ || stamp_ns_of(*pending_) != stamp_ns) return std::nullopt;
  std::optional<msg::RobotState> ready = std::move(pending_);
  pending_.reset();
  return ready;
}

}  // namespace icosa::components::locomotion
