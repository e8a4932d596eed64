#pragma once

#include <CLI/CLI.hpp>

namespace icosa::apps::cli {

// `icosa sim`: runs a world or one model headless and writes what happened.
void add_sim_command(CLI::App& app);

}  // namespace icosa::apps::cli
