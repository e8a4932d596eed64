#pragma once

#include <CLI/CLI.hpp>

namespace icosa::apps::cli {

// `icosa record`: records topics of the domain into a bag (one SQLite file).
void add_record_command(CLI::App& app);
// `icosa play BAG`: republishes a bag with its recorded timing.
void add_play_command(CLI::App& app);
// `icosa bag info BAG`: what a bag holds.
void add_bag_commands(CLI::App& app);

}  // namespace icosa::apps::cli
