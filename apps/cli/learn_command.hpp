#pragma once

#include <CLI/CLI.hpp>

namespace icosa::apps::cli {

// `icosa learn coordinate FILE`: runs a coordination experiment file (N statistical runs
// per variant in parallel, resumable) and writes curves with standard errors, a summary
// table and gnuplot figures.
void add_learn_command(CLI::App& app);

}  // namespace icosa::apps::cli
