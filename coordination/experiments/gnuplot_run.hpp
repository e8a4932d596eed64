#pragma once

// Drawing a figure with the gnuplot program (scripts come from gnuplot_script.hpp). A missing
// gnuplot is not an error anywhere in icosa: the data and the script are still written.

#include <filesystem>
#include <optional>
#include <string>

namespace icosa::coordination::experiments {

// The gnuplot executable on PATH, if any.
std::optional<std::filesystem::path> find_gnuplot();

struct PlotFiles {
  std::filesystem::path data;    // what the script reads (the caller writes it)
  std::filesystem::path script;  // <dir>/<stem>.gp, run in <dir> (so relative paths work)
  std::filesystem::path png;     // a picture the script draws: its existence means success
};

// Runs `gnuplot <stem>.gp` in the script's folder. Empty on success, else what went wrong
// (gnuplot's first error line).
std::string run_gnuplot(const std::filesystem::path& gnuplot, const PlotFiles& files);

// Writes `script` to files.script and runs it with the gnuplot on PATH: nullopt when there is
// none (only the script is written), "" when drawn, else what went wrong.
std::optional<std::string> draw_plot(const PlotFiles& files, const std::string& script);

}  // namespace icosa::coordination::experiments
