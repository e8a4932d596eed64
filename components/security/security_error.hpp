#pragma once

#include "sim/config/user_error.hpp"

namespace icosa::security {

// Security files that are missing, unreadable, expired or not signed by their CA. The
// message is one line naming the file.
using SecurityError = config::UserErrorKind<struct SecurityErrorTag>;

}  // namespace icosa::security
