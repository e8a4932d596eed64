#pragma once

// Runs an experiment file: every (variant, run) pair on a pool of threads, each finished
// run saved at once (so a restart resumes), then the aggregates, tables and figures.
//
// <out>/experiment.yaml           copy of the experiment file
// <out>/experiment.json           its fingerprint, kind, seed, variants
// <out>/runs/<variant>/run_<k>.json   one finished run (RunRecord)
// <out>/curves.csv                variant,curve,x,mean,stderr,n
// <out>/summary.csv, summary.json per variant and metric: mean, stderr, n
// <out>/<plot>.dat, .gp, .png     one figure per PlotSpec (gnuplot, pngcairo)

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "coordination/experiments/aggregation.hpp"
#include "coordination/experiments/experiment_file.hpp"
#include "coordination/experiments/experiment_kind.hpp"

namespace icosa::coordination::experiments {

struct ExperimentOptions {
  std::filesystem::path out_dir;
  std::optional<int> runs;     // overrides the file's `runs`
  std::optional<int> threads;  // overrides the file's `threads` (0 = all cores)
  // Discard the finished runs in out_dir (only runs/ and experiment.json are removed).
  bool fresh = false;
  // Once true, no further run starts; the runs in progress finish and are saved.
  const std::atomic<bool>* stop = nullptr;
  // Progress line and warnings (nullptr: silent). On a terminal the line is rewritten
  // in place every progress_period_s (default 0.25 s), otherwise printed every 5 s.
  std::FILE* log = stderr;
  std::optional<bool> log_is_terminal;  // default: isatty
  std::optional<double> progress_period_s;
  // The summary table and the list of files written (nullptr: silent).
  std::FILE* report = stdout;
  bool plots = true;
  // The gnuplot program; default: the one on PATH. A missing one only skips the PNGs.
  std::optional<std::filesystem::path> gnuplot;
};

struct ExperimentReport {
  std::size_t runs_total = 0;   // variants x runs
  std::size_t runs_loaded = 0;  // finished before, read back from out_dir
  std::size_t runs_done = 0;    // run in this session
  int threads = 0;
  bool interrupted = false;  // stopped before every run was done
  Aggregate aggregate;       // over every finished run
  std::vector<std::filesystem::path> written;
  std::vector<std::filesystem::path> plots;  // PNGs drawn
  std::vector<std::string> warnings;
};

// Throws sim::config::ConfigError when out_dir holds runs of a different experiment file (a
// changed kind, seed or params) and `fresh` is false; a run that throws stops the
// experiment (the finished runs stay saved) and is rethrown naming the variant and run.
ExperimentReport run_experiment(const ExperimentFile& file, const ExperimentKind& kind,
                                const ExperimentOptions& options);

}  // namespace icosa::coordination::experiments
