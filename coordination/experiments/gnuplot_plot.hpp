#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "coordination/experiments/aggregation.hpp"
#include "coordination/experiments/experiment_kind.hpp"
#include "coordination/experiments/gnuplot_run.hpp"
#include "coordination/experiments/gnuplot_script.hpp"

namespace icosa::coordination::experiments {

// Writes the data (<dir>/<stem>.dat: one block per variant, x mean stderr) and the script
// (<dir>/<stem>.gp: pngcairo, relative paths, editable; it draws <dir>/<stem>.png) of one
// figure: every variant that has the curve, its mean as a line with standard-error bars (with
// up to 40 points) or a shaded band (more points). nullopt when no variant has the curve.
std::optional<PlotFiles> write_plot_script(const std::filesystem::path& dir, const PlotSpec& spec,
                                           const Aggregate& aggregate);

}  // namespace icosa::coordination::experiments
