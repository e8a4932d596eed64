#pragma once

#include <CLI/CLI.hpp>

namespace icosa::apps::cli {

// `icosa node list`: processes on the domain and the components they host.
void add_node_commands(CLI::App& app);

}  // namespace icosa::apps::cli
