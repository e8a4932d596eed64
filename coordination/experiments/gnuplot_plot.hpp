#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "coordination/experiments/aggregation.hpp"
#include "coordination/experiments/experiment_kind.hpp"

namespace icosa::coordination {

// The gnuplot executable on PATH, if any.
std::optional<std::filesystem::path> find_gnuplot();

struct PlotFiles {
  std::filesystem::path data;    // <dir>/<stem>.dat: one block per variant (x mean stderr)
  std::filesystem::path script;  // <dir>/<stem>.gp: pngcairo, relative paths, editable
  std::filesystem::path png;     // <dir>/<stem>.png, made by running the script in <dir>
};

// Writes the data and script of one figure: every variant that has the curve, its mean as
// a line with standard-error bars (with up to 40 points) or a shaded band (more points).
// nullopt when no variant has the curve.
std::optional<PlotFiles> write_plot_script(const std::filesystem::path& dir, const PlotSpec& spec,
                                           const Aggregate& aggregate);

// Runs `gnuplot <stem>.gp` in the script's folder. Empty on success, else what went wrong
// (gnuplot's first error line).
std::string run_gnuplot(const std::filesystem::path& gnuplot, const PlotFiles& files);

// "text" as a gnuplot double-quoted string.
std::string gnuplot_string(const std::string& text);

}  // namespace icosa::coordination
