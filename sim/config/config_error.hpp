#pragma once

#include <string>

#include "sim/config/user_error.hpp"

namespace icosa::sim::config {

// Where in a user's file a problem is: file, 1-based line and column (0 when
// unknown) and the dotted field path, e.g. "components[1].params.rate_hz".
struct ConfigLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string field;
};

// An error a user can cause with a file, a flag or an environment variable.
// what() is one line a person can act on: "file:line:col: field 'x': problem".
class ConfigError : public UserError {
 public:
  ConfigError(ConfigLocation location, const std::string& problem);
  explicit ConfigError(const std::string& problem);

  const ConfigLocation& location() const { return location_; }

 private:
  ConfigLocation location_;
};

}  // namespace icosa::sim::config
