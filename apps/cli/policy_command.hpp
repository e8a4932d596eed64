#pragma once

#include <CLI/CLI.hpp>

namespace icosa::apps::cli {

// `icosa policy analyze FILE`: what a learned open-loop gait does inside the robot and how
// robust it is (dissertation 4.4-4.5, 5.3.5), as CSV, JSON and gnuplot figures.
void add_policy_command(CLI::App& app);

}  // namespace icosa::apps::cli
