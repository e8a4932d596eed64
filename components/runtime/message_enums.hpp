#pragma once

// The runtime's enums on the wire. Each lists its values in the order of its IDL enum
// (idl/component_status.idl, idl/log.idl), so a value converts by its number; the
// static_asserts hold the two lists together.

#include "components/runtime/lifecycle.hpp"
#include "components/runtime/log_level.hpp"
#include "components/runtime/status_level.hpp"
#include "icosa/msg/component_status.h"
#include "icosa/msg/log.h"

namespace icosa::components::runtime {

constexpr msg::LifecycleState to_message(LifecycleState state) {
  return static_cast<msg::LifecycleState>(state);
}
constexpr msg::StatusLevel to_message(StatusLevel level) {
  return static_cast<msg::StatusLevel>(level);
}
constexpr msg::LogLevel to_message(LogLevel level) { return static_cast<msg::LogLevel>(level); }

static_assert(to_message(LifecycleState::unconfigured) == msg::UNCONFIGURED &&
              to_message(LifecycleState::inactive) == msg::INACTIVE &&
              to_message(LifecycleState::active) == msg::ACTIVE &&
              to_message(LifecycleState::finalized) == msg::FINALIZED);
static_assert(to_message(StatusLevel::ok) == msg::STATUS_OK &&
              to_message(StatusLevel::warning) == msg::STATUS_WARNING &&
              to_message(StatusLevel::error) == msg::STATUS_ERROR);
static_assert(to_message(LogLevel::debug) == msg::LOG_DEBUG &&
              to_message(LogLevel::info) == msg::LOG_INFO &&
              to_message(LogLevel::warning) == msg::LOG_WARNING &&
              to_message(LogLevel::error) == msg::LOG_ERROR);

}  // namespace icosa::components::runtime
