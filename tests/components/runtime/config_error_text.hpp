#pragma once

#include <functional>
#include <string>

#include "sim/config/config_error.hpp"

namespace icosa::components::runtime {

// The sim::config::ConfigError text `action` throws, or "no error".
inline std::string config_error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const sim::config::ConfigError& error) {
    return error.what();
  }
  return "no error";
}

}  // namespace icosa::components::runtime
