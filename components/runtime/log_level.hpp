#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace icosa::components::runtime {

// How much a log line matters (the `log` topic's level).
enum class LogLevel { debug, info, warning, error };
std::string_view to_string(LogLevel level);
// The level named `name` ("warning"), if any; every name, from debug up.
std::optional<LogLevel> log_level_from(std::string_view name);
std::vector<std::string> log_level_names();

}  // namespace icosa::components::runtime
