#include "coordination/experiments/gnuplot_plot.hpp"

#include <fmt/core.h>

#include <algorithm>

#include "sim/config/atomic_file.hpp"

namespace icosa::coordination::experiments {
namespace {

constexpr std::size_t kMaxPointsForErrorBars = 40;

// Every variant's curve named spec.curve that has a point.
std::vector<const AggregatedCurve*> curves_to_draw(const PlotSpec& spec,
                                                   const Aggregate& aggregate) {
  std::vector<const AggregatedCurve*> curves;
  for (const auto& variant : aggregate.variants) {
    const AggregatedCurve* curve = aggregate.find_curve(variant, spec.curve);
    if (curve == nullptr) continue;
    const auto valid = std::count_if(curve->points.begin(), curve->points.end(),
                                     [](const CurvePoint& p) { return p.y.n > 0; });
    if (valid > 0) curves.push_back(curve);
  }
  return curves;
}

std::string plot_data(const PlotSpec& spec, const std::vector<const AggregatedCurve*>& curves) {
  std::string data =
      fmt::format("# curve '{}': one block per variant; columns x mean stderr\n", spec.curve);
  for (std::size_t i = 0; i < curves.size(); ++i) {
    if (i > 0) data += "\n\n";  // gnuplot: two blank lines start the next index
    data += "# " + curves[i]->variant + "\n";
    for (const auto& p : curves[i]->points) {
      if (p.y.n == 0) continue;
      data += fmt::format("{} {} {}\n", p.x, p.y.mean, p.y.standard_error);
    }
  }
  return data;
}

// Variant i's mean: a line with error bars, or a line over a shaded band.
void add_variant(std::vector<PlotSeries>& series, const std::string& data, std::size_t i,
                 const std::string& variant, bool bars) {
  const int colour = static_cast<int>(i) + 1;
  if (bars) {
    series.push_back(
        PlotSeries::file(data, fmt::format("index {} using 1:2:3 with yerrorlines lc {} lw 2 pt 7 "
                                           "ps 1",
                                           i, colour))
            .titled(variant));
    return;
  }
  series.push_back(PlotSeries::file(
      data, fmt::format("index {} using 1:($2-$3):($2+$3) with filledcurves lc {} fs transparent "
                        "solid 0.2 noborder",
                        i, colour)));
  series.push_back(
      PlotSeries::file(data, fmt::format("index {} using 1:2 with lines lc {} lw 2", i, colour))
          .titled(variant));
}

std::string plot_script(const PlotSpec& spec, const PlotFiles& files,
                        const std::vector<const AggregatedCurve*>& curves, bool bars) {
  const std::string data = files.data.filename().string();
  GnuplotScript gp;
  gp.comment("Made by `icosa learn coordinate` from curves.csv; restyle and rerun with")
      .comment("  cd <this folder> && gnuplot " + files.script.filename().string())
      .comment(fmt::format("{}: mean over runs of curve '{}', {} the standard error.", data,
                           spec.curve, bars ? "error bars show" : "the shaded band is"))
      .png_terminal(1000, 650, "Sans,11", false)
      .output(files.png.filename().string())
      .set_text("title", spec.title)
      .set_text("xlabel", spec.x_label)
      .set_text("ylabel", spec.y_label)
      .set("grid")
      .set("key outside right top");
  // Error bars: a margin so points on the edges (e.g. a one-point variant) stay visible.
  gp.set(bars ? "offsets graph 0.03, graph 0.03, graph 0.05, graph 0.05" : "autoscale xfix");
  std::vector<PlotSeries> series;
  for (std::size_t i = 0; i < curves.size(); ++i) {
    add_variant(series, data, i, curves[i]->variant, bars);
  }
  return gp.plot(series).text();
}

}  // namespace

std::optional<PlotFiles> write_plot_script(const std::filesystem::path& dir, const PlotSpec& spec,
                                           const Aggregate& aggregate) {
  const std::vector<const AggregatedCurve*> curves = curves_to_draw(spec, aggregate);
  if (curves.empty()) return std::nullopt;
  std::size_t most_points = 0;
  for (const AggregatedCurve* curve : curves) {
    most_points = std::max(most_points, curve->points.size());
  }
  PlotFiles files{dir / (spec.file_stem + ".dat"), dir / (spec.file_stem + ".gp"),
                  dir / (spec.file_stem + ".png")};
  const bool bars = most_points <= kMaxPointsForErrorBars;
  sim::config::write_file_atomically(files.data, plot_data(spec, curves));
  sim::config::write_file_atomically(files.script, plot_script(spec, files, curves, bars));
  return files;
}

}  // namespace icosa::coordination::experiments
