#include "coordination/experiments/experiment_runner.hpp"

#include <fmt/core.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <fstream>
#include <memory>
#include <set>

#include <nlohmann/json.hpp>

#include "coordination/experiments/gnuplot_plot.hpp"
#include "coordination/experiments/parallel_for.hpp"
#include "coordination/experiments/periodic_reporter.hpp"
#include "coordination/experiments/progress_line.hpp"
#include "coordination/experiments/run_record.hpp"
#include "coordination/experiments/run_seed.hpp"
#include "sim/config/atomic_file.hpp"
#include "sim/config/config_error.hpp"

namespace icosa::coordination::experiments {
namespace {

using Clock = std::chrono::steady_clock;

struct Job {
  std::size_t variant = 0;
  int run_index = 0;
};

void warn(const ExperimentOptions& options, ExperimentReport& report, const std::string& text) {
  report.warnings.push_back(text);
  if (options.log != nullptr) {
    fmt::print(options.log, "icosa: warning: {}\n", text);
    std::fflush(options.log);
  }
}

std::vector<std::string> checked_variants(const ExperimentKind& kind) {
  std::vector<std::string> variants = kind.variants();
  if (variants.empty()) throw std::logic_error("the experiment kind returned no variants");
  std::set<std::string> names;
  std::set<std::string> folders;
  for (const auto& v : variants) {
    if (!names.insert(v).second) throw std::logic_error("variant '" + v + "' appears twice");
    if (!folders.insert(variant_folder_name(v)).second) {
      throw std::logic_error("variant '" + v + "' maps to the same folder as another variant");
    }
  }
  return variants;
}

// The first entry under `runs` that is not a run record (runs/<variant>/run_<n>.json) or a
// folder of them, if any.
std::optional<std::filesystem::path> foreign_file_in(const std::filesystem::path& runs) {
  std::error_code error;
  if (!std::filesystem::is_directory(runs, error)) return std::nullopt;
  for (auto it = std::filesystem::recursive_directory_iterator(runs, error);
       !error && it != std::filesystem::recursive_directory_iterator(); it.increment(error)) {
    const std::filesystem::path& path = it->path();
    if (it->is_directory(error) && !it->is_symlink(error) && it.depth() == 0) continue;
    const std::string name = path.filename().string();
    const bool record =
        it.depth() == 1 && it->is_regular_file(error) && name.rfind("run_", 0) == 0 &&
        (path.extension() == ".json" || name.find(".json.tmp") != std::string::npos);
    if (!record) return path;
  }
  return std::nullopt;
}

// Refuses an output folder made from a different experiment file; --fresh clears it.
void prepare_out_dir(const ExperimentFile& file, const ExperimentOptions& options) {
  const std::filesystem::path manifest = options.out_dir / "experiment.json";
  std::error_code error;
  if (options.fresh) {
    // Only run records this runner wrote are cleared: `--out ~ --fresh` must not delete ~/runs.
    if (const auto stranger = foreign_file_in(options.out_dir / "runs")) {
      throw sim::config::ConfigError(fmt::format(
          "{}: --fresh clears only the run records of an experiment, and this folder holds {}; "
          "refusing to delete it (choose another --out)",
          (options.out_dir / "runs").string(), stranger->string()));
    }
    std::filesystem::remove_all(options.out_dir / "runs");
    std::filesystem::remove(manifest);
  }
  if (std::filesystem::exists(manifest, error)) {
    std::string previous;
    try {
      std::ifstream in(manifest);
      previous = nlohmann::json::parse(in).at("fingerprint").get<std::string>();
    } catch (const std::exception&) {
      previous = "(unreadable)";
    }
    if (previous != file.fingerprint) {
      throw sim::config::ConfigError(fmt::format(
          "{}: holds runs of a different version of {} (its kind, seed or params changed); "
          "rerun with --fresh to discard them, or choose another --out",
          options.out_dir.string(), file.path.string()));
    }
  }
}

void write_manifest(const ExperimentFile& file, const ExperimentOptions& options,
                    const std::vector<std::string>& variants) {
  nlohmann::ordered_json json;
  json["fingerprint"] = file.fingerprint;
  json["file"] = file.path.string();
  json["kind"] = file.kind;
  json["seed"] = file.seed;
  json["variants"] = variants;
  sim::config::write_file_atomically(options.out_dir / "experiment.json", json.dump(2) + "\n");
  sim::config::write_file_atomically(options.out_dir / "experiment.yaml", file.text);
}

void check_result(const RunResult& result) {
  for (const Curve& curve : result.curves) {
    if (curve.x.size() != curve.y.size()) {
      throw std::logic_error(fmt::format("curve '{}' has {} x but {} y values", curve.name,
                                         curve.x.size(), curve.y.size()));
    }
  }
}

// The runs of one experiment: those finished before (read back) and the jobs left to run.
struct Session {
  std::vector<std::string> variants;
  int runs = 0;
  std::vector<std::vector<std::optional<RunResult>>> results;  // [variant][run index]
  std::vector<std::size_t> loaded_per_variant;
  std::vector<Job> jobs;
  std::unique_ptr<std::atomic<double>[]> fraction;  // per job, in [0, 1]
  std::atomic<std::size_t> finished{0};             // jobs done in this session
  Clock::time_point start = Clock::now();
};

// The finished run `k` of variant `v` in the output folder, if it is there and sound.
std::optional<RunRecord> finished_run(const ExperimentFile& file, const ExperimentOptions& options,
                                      ExperimentReport& report, const std::string& variant, int k) {
  const auto path = run_record_path(options.out_dir, variant, k);
  std::optional<RunRecord> record;
  try {
    record = load_run_record(path);
  } catch (const std::exception& error) {
    warn(options, report, std::string(error.what()) + "; running it again");
  }
  if (record && record->fingerprint != file.fingerprint) {
    throw sim::config::ConfigError(
        fmt::format("{}: made from a different version of {} (its kind, seed or params changed); "
                    "rerun with --fresh to discard the old runs, or choose another --out",
                    path.string(), file.path.string()));
  }
  if (record && (record->variant != variant || record->run_index != k)) {
    warn(options, report, path.string() + ": holds another run; running it again");
    record.reset();
  }
  return record;
}

// Finished runs are read back; the rest become jobs.
void load_finished_runs(const ExperimentFile& file, const ExperimentOptions& options,
                        ExperimentReport& report, Session& session) {
  const std::size_t variants = session.variants.size();
  session.results.assign(
      variants, std::vector<std::optional<RunResult>>(static_cast<std::size_t>(session.runs)));
  session.loaded_per_variant.assign(variants, 0);
  for (int k = 0; k < session.runs; ++k) {
    for (std::size_t v = 0; v < variants; ++v) {
      if (auto record = finished_run(file, options, report, session.variants[v], k)) {
        session.results[v][static_cast<std::size_t>(k)] = std::move(record->result);
        ++session.loaded_per_variant[v];
        ++report.runs_loaded;
      } else {
        session.jobs.push_back({v, k});
      }
    }
  }
  session.fraction = std::make_unique<std::atomic<double>[]>(session.jobs.size());
  for (std::size_t i = 0; i < session.jobs.size(); ++i) session.fraction[i].store(0.0);
}

// Runs one job and saves its record at once (so a restart resumes after it).
void run_job(const ExperimentFile& file, const ExperimentKind& kind,
             const ExperimentOptions& options, Session& session, std::size_t i) {
  const Job& job = session.jobs[i];
  RunContext context;
  context.variant = session.variants[job.variant];
  context.run_index = job.run_index;
  context.seed = derive_run_seed(file.seed, context.variant, job.run_index);
  context.layout_seed = derive_run_seed(file.seed, "layout", job.run_index);
  context.out_dir = options.out_dir;
  std::atomic<double>& fraction = session.fraction[i];
  context.progress = [&fraction](double f) {
    fraction.store(std::clamp(f, 0.0, 1.0), std::memory_order_relaxed);
  };
  const auto run_start = Clock::now();
  RunResult result = kind.run(context);
  check_result(result);
  RunRecord record{context.variant,
                   job.run_index,
                   context.seed,
                   file.fingerprint,
                   std::chrono::duration<double>(Clock::now() - run_start).count(),
                   result};
  save_run_record(run_record_path(options.out_dir, context.variant, job.run_index), record);
  session.results[job.variant][static_cast<std::size_t>(job.run_index)] = std::move(result);
  fraction.store(1.0);
  session.finished.fetch_add(1);
}

ProgressSnapshot snapshot_of(const Session& session, const ExperimentReport& report) {
  ProgressSnapshot s;
  s.jobs_total = report.runs_total;
  s.jobs_done = report.runs_loaded + session.finished.load();
  s.variants = session.variants;
  std::vector<double> done(session.variants.size());
  for (std::size_t v = 0; v < session.variants.size(); ++v) {
    done[v] = static_cast<double>(session.loaded_per_variant[v]);
  }
  double fractions = 0.0;
  for (std::size_t i = 0; i < session.jobs.size(); ++i) {
    const double f = session.fraction[i].load(std::memory_order_relaxed);
    done[session.jobs[i].variant] += f;
    fractions += f;
  }
  for (const double d : done) s.variant_fraction.push_back(d / session.runs);
  s.session_fraction =
      session.jobs.empty() ? 1.0 : fractions / static_cast<double>(session.jobs.size());
  s.elapsed_s = std::chrono::duration<double>(Clock::now() - session.start).count();
  return s;
}

void print_start(const ExperimentFile& file, const ExperimentOptions& options,
                 const ExperimentReport& report, const Session& session) {
  if (options.log == nullptr) return;
  fmt::print(options.log,
             "icosa learn coordinate: {} ({}): {} variants x {} runs; {} finished before, {} "
             "to run on {} threads -> {}\n",
             file.path.string(), file.kind, session.variants.size(), session.runs,
             report.runs_loaded, session.jobs.size(), report.threads, options.out_dir.string());
  std::fflush(options.log);
}

// A failed run, rethrown naming its variant and run (a user error as it is).
[[noreturn]] void rethrow_failure(const JobFailure& failure, const Session& session) {
  const Job& job = session.jobs[failure.index];
  try {
    std::rethrow_exception(failure.error);
  } catch (const sim::config::ConfigError&) {
    throw;
  } catch (const std::exception& error) {
    throw std::runtime_error(fmt::format("variant '{}' run {}: {}", session.variants[job.variant],
                                         job.run_index, error.what()));
  }
}

// The pool: each worker takes the next job until none is left, a stop is asked or a run
// failed. The progress line is refreshed in place on a terminal, a line every 5 s otherwise.
void run_jobs(const ExperimentFile& file, const ExperimentKind& kind,
              const ExperimentOptions& options, ExperimentReport& report, Session& session) {
  const bool terminal = options.log_is_terminal.value_or(is_terminal(options.log));
  const double period = options.progress_period_s.value_or(terminal ? 0.25 : 5.0);
  ProgressPrinter printer(options.log, terminal);
  const std::size_t width = terminal ? terminal_width(options.log) - 1 : 200;
  const auto print_progress = [&] {
    printer.print(format_progress_line(snapshot_of(session, report), width));
  };
  std::optional<PeriodicReporter> reporter;
  if (!session.jobs.empty() && options.log != nullptr) reporter.emplace(period, print_progress);
  JobFailure failure;
  parallel_for(
      session.jobs.size(), report.threads,
      [&](std::size_t i) {
        run_job(file, kind, options, session, i);
        if (reporter) reporter->wake();
      },
      [&] { return options.stop != nullptr && options.stop->load(); }, &failure);
  if (reporter) {
    reporter->stop();
    print_progress();
    printer.finish();
  }
  report.runs_done = session.finished.load();
  if (failure.error) rethrow_failure(failure, session);
}

// Writes curves.csv, summary.csv and summary.json of the finished runs, in run-index order;
// false when no run has finished.
bool write_aggregates(const ExperimentOptions& options, const Session& session,
                      ExperimentReport& report) {
  std::vector<std::vector<const RunResult*>> finished_runs(session.variants.size());
  std::size_t any = 0;
  for (std::size_t v = 0; v < session.variants.size(); ++v) {
    for (const auto& result : session.results[v]) {
      if (result) finished_runs[v].push_back(&*result);
    }
    any += finished_runs[v].size();
  }
  if (any == 0) return false;
  report.aggregate = aggregate_runs(session.variants, finished_runs);
  const auto write = [&](const std::string& name, const std::string& content) {
    sim::config::write_file_atomically(options.out_dir / name, content);
    report.written.push_back(options.out_dir / name);
  };
  write("curves.csv", curves_csv(report.aggregate));
  write("summary.csv", summary_csv(report.aggregate));
  write("summary.json", summary_json(report.aggregate).dump(2) + "\n");
  return true;
}

// One figure per PlotSpec; without gnuplot only the data and scripts (and one warning).
void draw_plots(const ExperimentKind& kind, const ExperimentOptions& options,
                ExperimentReport& report) {
  const auto gnuplot = options.gnuplot ? options.gnuplot : find_gnuplot();
  const bool have_gnuplot = gnuplot && access(gnuplot->c_str(), X_OK) == 0;
  bool warned = false;
  for (const PlotSpec& spec : kind.plots()) {
    const auto files = write_plot_script(options.out_dir, spec, report.aggregate);
    if (!files) {
      warn(options, report,
           fmt::format("plot {}: no run returned a curve named '{}'", spec.file_stem, spec.curve));
      continue;
    }
    report.written.push_back(files->data);
    report.written.push_back(files->script);
    if (!have_gnuplot) {
      if (!warned) {
        warn(options, report,
             "gnuplot not found: the CSV files and plot scripts are written but no PNG; "
             "install it with 'sudo apt-get install gnuplot-nox' and run the .gp scripts");
      }
      warned = true;
      continue;
    }
    const std::string problem = run_gnuplot(*gnuplot, *files);
    if (problem.empty()) {
      report.plots.push_back(files->png);
      report.written.push_back(files->png);
    } else {
      warn(options, report, problem);
    }
  }
}

// The summary table and the files written, on options.report.
void print_summary(const ExperimentOptions& options, const ExperimentReport& report) {
  if (options.report == nullptr) return;
  if (report.interrupted) {
    fmt::print(options.report, "interrupted: {} of {} runs finished (rerun to resume)\n",
               report.runs_loaded + report.runs_done, report.runs_total);
  }
  fmt::print(options.report, "{}", summary_table(report.aggregate));
  fmt::print(options.report, "wrote {} files in {}: curves.csv, summary.csv, summary.json",
             report.written.size(), options.out_dir.string());
  if (!report.plots.empty()) fmt::print(options.report, ", {} plots", report.plots.size());
  fmt::print(options.report, "\n");
  std::fflush(options.report);
}

}  // namespace

ExperimentReport run_experiment(const ExperimentFile& file, const ExperimentKind& kind,
                                const ExperimentOptions& options) {
  ExperimentReport report;
  Session session;
  session.variants = checked_variants(kind);
  session.runs = options.runs.value_or(file.runs);
  if (session.runs < 1) throw sim::config::ConfigError("--runs must be at least 1");
  prepare_out_dir(file, options);
  load_finished_runs(file, options, report, session);
  write_manifest(file, options, session.variants);
  report.runs_total = session.variants.size() * static_cast<std::size_t>(session.runs);
  report.threads = worker_count(options.threads.value_or(file.threads), session.jobs.size());
  print_start(file, options, report, session);
  session.start = Clock::now();
  run_jobs(file, kind, options, report, session);
  report.interrupted = report.runs_loaded + report.runs_done < report.runs_total;
  if (!write_aggregates(options, session, report)) {
    if (options.report != nullptr && report.interrupted) {
      fmt::print(options.report, "interrupted: 0 of {} runs finished\n", report.runs_total);
      std::fflush(options.report);
    }
    return report;
  }
  if (options.plots) draw_plots(kind, options, report);
  print_summary(options, report);
  return report;
}

}  // namespace icosa::coordination::experiments
