#pragma once

#include <CLI/CLI.hpp>

namespace icosa::apps::cli {

// `icosa sense trials`: flop and roll on what a real robot can know (the sensor models and
// the state estimator, headless) beside the same trials on the truth.
void add_sense_command(CLI::App& app);

}  // namespace icosa::apps::cli
