#pragma once

#include <CLI/CLI.hpp>

namespace icosa::apps::cli {

// `icosa topic list | echo | hz`.
void add_topic_commands(CLI::App& app);

}  // namespace icosa::apps::cli
