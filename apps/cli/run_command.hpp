#pragma once

#include <CLI/CLI.hpp>

namespace icosa::apps::cli {

// `icosa run FILE.yaml`: hosts the components a container file names.
void add_run_command(CLI::App& app);
// `icosa components`: lists the component types a file can name.
void add_components_command(CLI::App& app);

}  // namespace icosa::apps::cli
