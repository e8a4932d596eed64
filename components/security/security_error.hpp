#pragma once

#include <stdexcept>

namespace icosa::security {

// Security files that are missing, unreadable, expired or not signed by their CA. The
// message is one line naming the file.
class SecurityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace icosa::security
