#pragma once

#include "sim/config/user_error.hpp"

namespace icosa::components::security {

// Security files that are missing, unreadable, expired or not signed by their CA. The
// message is one line naming the file.
using SecurityError = sim::config::UserErrorKind<struct SecurityErrorTag>;

}  // namespace icosa::components::security
