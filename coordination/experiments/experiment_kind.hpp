#pragma once

// The extension contract of `icosa learn coordinate`: an experiment kind reads its
// parameters once and then runs one statistical run of one variant at a time. The runner
// (experiment_runner.hpp) owns everything else: parallel runs, seeds, progress, resuming,
// CSV curves with standard errors, the summary table and the plots.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sim/config/yaml_field.hpp"

namespace icosa::coordination::experiments {

// One learning curve of one run: y at each x (x is usually the episode or the
// information fraction). Runs of a variant must return curves with the same x.
struct Curve {
  std::string name;
  std::vector<double> x;
  std::vector<double> y;
};

// What one statistical run returns: its curves and its final scalar metrics
// (e.g. "final_G", "pois_observed"), averaged over runs in the summary table.
struct RunResult {
  std::vector<Curve> curves;
  std::map<std::string, double> metrics;
};

// Where one run stands: which variant and run, its seed (derived by the runner from the
// experiment seed, the variant and the run index), and a progress callback taking the
// fraction done in [0, 1] (cheap; call it every few episodes).
struct RunContext {
  std::string variant;
  int run_index = 0;
  std::uint64_t seed = 0;
  // The same for every variant of one run index (seed and index only): what a kind draws
  // from it (POI layouts) is shared by all variants, so they are compared paired.
  std::uint64_t layout_seed = 0;
  // The experiment's output folder (--out): where a kind may write files of its own, e.g.
  // learned policies (write them with sim::config::write_file_atomically; runs run in parallel).
  std::filesystem::path out_dir;
  std::function<void(double fraction_done)> progress = [](double) {};
};

// A figure the runner draws from the aggregated curves: every variant's mean curve named
// `curve` (with standard-error bars) on one plot.
struct PlotSpec {
  std::string file_stem;  // e.g. "fig6_11_score" -> fig6_11_score.png
  std::string title;
  std::string x_label;
  std::string y_label;
  std::string curve;  // Curve::name to draw
};

class ExperimentKind {
 public:
  virtual ~ExperimentKind() = default;
  // Names of the variants this experiment file asks for (e.g. "helm-D", "flat-G").
  virtual std::vector<std::string> variants() const = 0;
  // One statistical run of one variant; must be deterministic in context.seed and
  // safe to call from several threads at once on the same object (const).
  virtual RunResult run(const RunContext& context) const = 0;
  virtual std::vector<PlotSpec> plots() const = 0;
};

// Builds a kind from the experiment file's `params:` map (errors via field.fail()).
using ExperimentFactory =
    std::function<std::unique_ptr<ExperimentKind>(const sim::config::YamlField& params)>;

// Kinds register once at start-up (see register_coordination_experiments()).
void register_experiment_kind(const std::string& kind, ExperimentFactory factory);
std::unique_ptr<ExperimentKind> make_experiment_kind(const std::string& kind,
                                                     const sim::config::YamlField& params);
std::vector<std::string> experiment_kind_names();

}  // namespace icosa::coordination::experiments
