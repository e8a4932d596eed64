#pragma once

#include "components/runtime/clock.hpp"
#include "icosa/msg/common.h"

namespace icosa::components::runtime {

// Conversions between our Timestamp and the Time carried by every message.
msg::Time to_message_time(Timestamp time);
Timestamp from_message_time(const msg::Time& time);
// A message's stamp in seconds since its clock's epoch.
double seconds_of(const msg::Time& time);

}  // namespace icosa::components::runtime
