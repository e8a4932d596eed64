#pragma once

#include <CLI/CLI.hpp>

namespace icosa::apps::cli {

// `icosa security init DIR` and `icosa security check DIR --identity NAME`.
void add_security_commands(CLI::App& app);

}  // namespace icosa::apps::cli
