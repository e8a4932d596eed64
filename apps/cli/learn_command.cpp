#include "apps/cli/learn_command.hpp"

#include <fmt/core.h>
#include <signal.h>

#include <atomic>
#include <cstdlib>
#include <functional>
#include <memory>
#include <optional>
#include <thread>

#include "apps/cli/cli_common.hpp"
#include "apps/cli/kind_registry.hpp"
#include "components/runtime/termination_signal.hpp"
#include "coordination/builtin_experiments.hpp"
#include "coordination/experiments/experiment_file.hpp"
#include "coordination/experiments/experiment_kind.hpp"
#include "coordination/experiments/experiment_runner.hpp"
#include "coordination/experiments/progress_line.hpp"
#include "coordination/locomotion/flop_roll/flop_roll_experiment.hpp"
#include "coordination/locomotion/mpi_team_runner.hpp"
#include "coordination/locomotion/openloop/openloop_experiment.hpp"
#include "sim/config/name_list.hpp"

namespace icosa::apps::cli {

namespace flop_roll = coordination::locomotion::flop_roll;

namespace openloop = coordination::locomotion::openloop;
namespace {

struct CoordinateOptions {
  std::string file;
  std::string out_dir;  // default: runs/<file stem>
  std::optional<int> runs;
  std::optional<int> threads;
  bool fresh = false;
  bool no_plots = false;
};

// Exit code of a run stopped by Ctrl-C (the shell's convention for SIGINT).
constexpr int kExitInterrupted = 128 + SIGINT;

// Turns SIGINT/SIGTERM (blocked in every thread by main()) into a stop request: the runs
// in progress finish and are saved. A second signal quits at once; every finished run is
// already on disk.
class StopOnSignal {
 public:
  StopOnSignal()
      : watcher_([this] {
          while (!done_.load()) {
            if (components::runtime::wait_for_termination(0.1) == 0) continue;
            if (!stop_.exchange(true)) {
              fmt::print(stderr,
                         "\nicosa: stopping after the runs in progress (Ctrl-C again quits at "
                         "once; finished runs are kept)\n");
            } else {
              fmt::print(stderr, "\nicosa: quitting; rerun the same command to resume\n");
              std::fflush(stderr);
              std::_Exit(kExitInterrupted);
            }
          }
        }) {}
  ~StopOnSignal() {
    done_.store(true);
    watcher_.join();
  }
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;
  const std::atomic<bool>* flag() const { return &stop_; }

 private:
  std::atomic<bool> stop_{false};
  std::atomic<bool> done_{false};
  std::thread watcher_;
};

int run_coordinate(const CoordinateOptions& options) {
  const coordination::experiments::ExperimentFile file =
      coordination::experiments::load_experiment_file(options.file);
  const auto kind = coordination::experiments::make_experiment_kind(file.kind, file.params);
  coordination::experiments::ExperimentOptions runner;
  runner.out_dir = options.out_dir.empty() ? std::filesystem::path("runs") / file.path.stem()
                                           : std::filesystem::path(options.out_dir);
  runner.runs = options.runs;
  runner.threads = options.threads;
  runner.fresh = options.fresh;
  runner.plots = !options.no_plots;
  const StopOnSignal stop;
  runner.stop = stop.flag();
  const coordination::experiments::ExperimentReport report =
      coordination::experiments::run_experiment(file, *kind, runner);
  return report.interrupted ? kExitInterrupted : kExitOk;
}

struct RollOptions {
  std::string file;
  std::string out_dir;  // default: runs/<file stem>
  bool resume = false;
  std::optional<unsigned> threads;
};

// How one kind of experiment learns: its scorer (what MPI workers run too) and its loop.
template <class Experiment>
struct RollKind {
  std::function<std::unique_ptr<coordination::locomotion::BatchScorer>(const Experiment&)>
      make_scorer;
  std::function<coordination::locomotion::LearningReport(
      const Experiment&, const coordination::locomotion::LearningOptions&)>
      run;
};

template <class Experiment>
int learn_roll(const RollOptions& options, const Experiment& experiment,
               const RollKind<Experiment>& kind, coordination::locomotion::TeamRunner* runner);

// Under mpirun: rank 0 learns and coordinates, every other rank scores its share of each
// batch. Each rank steps its robots on one thread unless --threads says otherwise (one
// rank per core is MPI's way; one rank per machine wants --threads 0).
template <class Experiment>
int run_roll_kind(const RollOptions& options, Experiment experiment,
                  const RollKind<Experiment>& kind) {
  if (!coordination::locomotion::launched_by_mpi()) {
    if (options.threads) experiment.threads = *options.threads;
    return learn_roll(options, experiment, kind, nullptr);
  }
  experiment.threads = options.threads.value_or(1);
  const coordination::locomotion::MpiSession mpi;
  if (mpi.rank() != 0) {
    const auto scorer = kind.make_scorer(experiment);
    coordination::locomotion::serve_teams(*scorer);
    return kExitOk;
  }
  coordination::locomotion::MpiTeamRunner runner(mpi, kind.make_scorer(experiment));
  fmt::print(stderr, "icosa: {} MPI ranks: rank 0 coordinates, {} score episodes\n", mpi.size(),
             runner.workers() > 0 ? std::to_string(runner.workers()) : std::string("it also"));
  return learn_roll(options, experiment, kind, &runner);
}

// Learns with the kind a file names, from the file.
using RollRunner = std::function<int(const RollOptions&)>;

// A kind of `learn roll` from its experiment loader, its evaluator (what scores a batch, on MPI
// workers too) with the evaluator's setup, and its learning loop.
template <class Evaluator, class Experiment, class Setup>
RollRunner roll_runner(Experiment (*load)(const std::filesystem::path&),
                       Setup (*setup_of)(const Experiment&),
                       coordination::locomotion::LearningReport (*run)(
                           const Experiment&, const coordination::locomotion::LearningOptions&)) {
  const RollKind<Experiment> kind{
      [setup_of](const Experiment& e) -> std::unique_ptr<coordination::locomotion::BatchScorer> {
        return std::make_unique<Evaluator>(setup_of(e));
      },
      run};
  return [load, kind](const RollOptions& options) {
    return run_roll_kind(options, load(options.file), kind);
  };
}

const KindRegistry<RollRunner>& roll_kinds() {
  static const auto kinds =
      KindRegistry<RollRunner>("a rolling experiment", " or ")
          .add("openloop_roll", roll_runner<openloop::OpenLoopEvaluator>(
                                    openloop::load_openloop_experiment, openloop::openloop_setup_of,
                                    openloop::run_openloop_experiment))
          .add("flop_roll", roll_runner<flop_roll::FlopRollEvaluator>(
                                flop_roll::load_flop_roll_experiment, flop_roll::flop_roll_setup_of,
                                flop_roll::run_flop_roll_experiment));
  return kinds;
}

int run_roll(const RollOptions& options) {
  const std::string kind = coordination::locomotion::experiment_kind_of(options.file);
  return roll_kinds().find(kind, options.file)(options);
}

template <class Experiment>
int learn_roll(const RollOptions& options, const Experiment& experiment,
               const RollKind<Experiment>& kind, coordination::locomotion::TeamRunner* runner) {
  coordination::locomotion::LearningOptions run;
  run.runner = runner;
  run.out_dir = options.out_dir.empty()
                    ? std::filesystem::path("runs") / std::filesystem::path(options.file).stem()
                    : std::filesystem::path(options.out_dir);
  run.resume = options.resume;
  const StopOnSignal stop;
  run.stop = stop.flag();
  coordination::experiments::ProgressPrinter printer(
      stderr, coordination::experiments::is_terminal(stderr));
  run.progress = [&](const coordination::locomotion::GenerationLine& line) {
    const double done = static_cast<double>(line.episodes) / static_cast<double>(line.budget);
    printer.print(fmt::format(
        "generation {} | episodes {}/{} | best {:.2f} m | mean {:.2f} m | infeasible {:.0f}% | "
        "best so far {:.2f} m | {} elapsed, ETA {}",
        line.generation, line.episodes, line.budget, line.best_m, line.mean_m,
        100.0 * line.infeasible_fraction, line.best_so_far_m,
        coordination::experiments::format_duration(line.elapsed_s),
        coordination::experiments::format_duration(done > 0 ? line.elapsed_s * (1.0 - done) / done
                                                            : -1.0)));
  };
  const coordination::locomotion::LearningReport report = kind.run(experiment, run);
  printer.finish();
  fmt::print("{} generations, {} episodes, best team {:.3f} m; results in {}\n", report.generations,
             report.episodes, report.best_m, run.out_dir.string());
  if (report.interrupted) {
    fmt::print(stderr, "icosa: stopped; `icosa learn roll {} --out {} --resume` continues\n",
               options.file, run.out_dir.string());
    return kExitInterrupted;
  }
  return kExitOk;
}

std::string known_kinds() {
  const auto names = coordination::experiments::experiment_kind_names();
  return names.empty() ? "(none built in yet)" : sim::config::join_names(names);
}

}  // namespace

void add_learn_command(CLI::App& app) {
  coordination::register_coordination_experiments();
  CLI::App* learn = app.add_subcommand("learn", "Learning experiments (see docs/coordination.md)");

  auto [coordinate, options] = add_command<CoordinateOptions>(
      *learn, "coordinate",
      "Run a coordination experiment file: every variant's statistical runs in parallel "
      "(resumable), then curves.csv with standard errors, summary.csv/json, a summary table "
      "and gnuplot figures",
      run_coordinate);
  coordinate->footer("Experiment kinds: " + known_kinds() +
                     "\nExamples: config/experiments/*.yaml. Ctrl-C stops after the runs in "
                     "progress; the same command resumes.");
  coordinate->add_option("file", options->file, "experiment YAML file (config/experiments/)")
      ->required();
  coordinate->add_option("--out", options->out_dir,
                         "output folder (default: runs/<file stem>); finished runs there are "
                         "reused");
  coordinate
      ->add_option("--runs", options->runs, "statistical runs per variant (default: the file's)")
      ->check(CLI::PositiveNumber);
  coordinate
      ->add_option("--threads", options->threads,
                   "worker threads, 0 = all cores (default: the file's)")
      ->check(CLI::NonNegativeNumber);
  coordinate->add_flag("--fresh", options->fresh,
                       "discard the finished runs in the output folder and start over");
  coordinate->add_flag("--no-plots", options->no_plots, "write the CSV files only, no figures");

  auto [roll, roll_options] = add_command<RollOptions>(
      *learn, "roll",
      "Learn rolling by cooperative coevolution: open-loop signals (kind openloop_roll, "
      "dissertation chapter 4) or flop and roll toward a goal (kind flop_roll, chapter 5); one "
      "population per muscle (or role), random teams scored on the Simbody world; writes "
      "curve.csv, best_policy.yaml, a plot and a checkpoint every generation",
      run_roll);
  roll->footer(
      "The experiment file's keys: coordination/locomotion/learning_run.hpp, "
      "openloop_experiment.hpp and flop_roll_experiment.hpp; examples: "
      "config/experiments/openloop_roll.yaml, config/experiments/flop_roll.yaml. Ctrl-C stops "
      "after the "
      "generation in progress; --resume continues to the identical curve. Across ranks and "
      "machines: mpirun -np N icosa learn roll FILE (rank 0 coordinates; the same curve).");
  roll->add_option("file", roll_options->file,
                   "experiment YAML file (kind: openloop_roll or flop_roll)")
      ->required();
  roll->add_option("--out", roll_options->out_dir, "run folder (default: runs/<file stem>)");
  roll->add_flag("--resume", roll_options->resume,
                 "continue the run checkpointed in the run folder");
  roll->add_option("--threads", roll_options->threads,
                   "threads stepping the world, 0 = all cores (default: the file's; under "
                   "mpirun 1 per rank)");
}

}  // namespace icosa::apps::cli
