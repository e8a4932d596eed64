#pragma once

#include <CLI/CLI.hpp>

namespace icosa::apps::cli {

// `icosa policy trials POLICY`: the chapter 5 experiments on a flop-and-roll policy.
void add_policy_trials_command(CLI::App& policy);

}  // namespace icosa::apps::cli
