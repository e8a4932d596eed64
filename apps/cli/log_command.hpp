#pragma once

#include <CLI/CLI.hpp>

namespace icosa::apps::cli {

// `icosa log`: follows the `log` topic with level, component and node filters.
void add_log_command(CLI::App& app);

}  // namespace icosa::apps::cli
