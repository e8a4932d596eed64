#pragma once

#include <CLI/CLI.hpp>

namespace icosa::apps::cli {

// `icosa ris bar|multirobot`: discovers Reward Interaction Spaces (Algorithm 4) and prints
// or writes them (Table 6.1, Figure 6.4).
void add_ris_command(CLI::App& app);

}  // namespace icosa::apps::cli
