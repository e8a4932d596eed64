#pragma once

#include <CLI/CLI.hpp>

namespace icosa::cli {

// `icosa view`: the live 3D viewer in the browser (and for Foxglove / Lichtblick).
void add_view_command(CLI::App& app);

}  // namespace icosa::cli
