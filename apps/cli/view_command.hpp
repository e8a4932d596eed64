#pragma once

#include <CLI/CLI.hpp>

namespace icosa::apps::cli {

// `icosa view`: the live 3D viewer in the browser (and for Foxglove / Lichtblick).
void add_view_command(CLI::App& app);

}  // namespace icosa::apps::cli
