#pragma once

#include <CLI/CLI.hpp>

namespace icosa::cli {

// `icosa security init DIR` and `icosa security check DIR --identity NAME`.
void add_security_commands(CLI::App& app);

}  // namespace icosa::cli
