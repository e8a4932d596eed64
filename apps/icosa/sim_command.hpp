#pragma once

#include <CLI/CLI.hpp>

namespace icosa::cli {

// `icosa sim`: runs a world or one model headless and writes what happened.
void add_sim_command(CLI::App& app);

}  // namespace icosa::cli
