#pragma once

#include <string_view>

namespace icosa::runtime {

// How much a log line matters (the `log` topic's level).
enum class LogLevel { debug, info, warning, error };
std::string_view to_string(LogLevel level);

}  // namespace icosa::runtime
