#include "apps/cli/sense_command.hpp"

#include <fmt/core.h>

#include <cstdint>
#include <filesystem>
#include <stdexcept>

#include "apps/cli/cli_common.hpp"
#include "components/sensing/headless/sensing_report.hpp"
#include "coordination/experiments/progress_line.hpp"
#include "coordination/locomotion/flop_roll/flop_roll_trials.hpp"
#include "sim/config/config_error.hpp"

namespace icosa::apps::cli {

namespace flop_roll = coordination::locomotion::flop_roll;
namespace headless = components::sensing::headless;
namespace {

struct SenseTrialsOptions {
  std::string policy;
  std::string out_dir = "runs/sensing";
  std::vector<std::uint64_t> seeds{1, 2, 3};
  std::vector<std::string> variants;  // empty: all
  std::vector<std::string> groups{"directions"};
  double tolerance_m = 1.0;
  double start_jitter_mm = 1000.0 * headless::kDefaultStartJitterM;
  unsigned threads = 0;
};

std::vector<headless::SensingTrial> build_trials(const SenseTrialsOptions& options,
                                                 const flop_roll::FlopRollPolicy& policy) {
  const auto rolls =
      flop_roll::chapter5_trials_of(options.policy, policy, 1, options.tolerance_m, options.groups);
  try {
    return headless::sensing_trials(headless::sensing_variants_named(options.variants),
                                    options.seeds, rolls, options.start_jitter_mm / 1000.0);
  } catch (const std::invalid_argument& error) {
    throw sim::config::ConfigError(std::string("--variant: ") + error.what());
  }
}

// "0.71/1.04" against `reference`, or blanks when the variant was not compared with it.
std::string speed_cell(const headless::VariantSummary& v, const std::string& reference) {
  for (const headless::SpeedComparison& c : v.speed) {
    if (c.reference == reference && !c.ratio.empty())
      return fmt::format("{:.2f}/{:.2f}", c.min, c.mean);
  }
  return "";
}

void print_summary(const headless::SensingReport& report) {
  fmt::print("speed: distance over the reference's, per direction over the seeds: min/mean\n");
  fmt::print("{:<13} {:>6} {:>6} {:>11} {:>13} {:>8} {:>8} {:>7} {:>7}\n", "variant", "trials",
             "goals", "vs truth", "vs sampled", "face ok", "orient", "drift", "pos rms");
  for (const headless::VariantSummary& v : report.variants) {
    fmt::print("{:<13} {:>6} {:>6} {:>11} {:>13}", v.variant, v.trials, v.reached,
               speed_cell(v, "truth"), speed_cell(v, "truth_sampled"));
    if (v.accuracy) {
      fmt::print(" {:>7.2f}% {:>6.2f}deg {:>6.2f}% {:>6.3f}m",
                 100.0 * v.accuracy->base_face_right_fraction(), v.accuracy->orientation_rms_deg,
                 100.0 * v.accuracy->drift_fraction(), v.accuracy->position_rms_m);
    }
    fmt::print("\n");
  }
  for (const headless::VariantSummary& v : report.variants) {
    for (const headless::SpeedComparison& c : v.speed) {
      if (c.ratio.empty()) continue;
      fmt::print("{} over {} per direction (+- standard error):", v.variant, c.reference);
      for (std::size_t d = 0; d < c.ratio.size(); ++d)
        fmt::print(" {:.2f}+-{:.2f}", c.ratio[d], c.error[d]);
      fmt::print("\n");
    }
  }
}

int run_sense_trials(const SenseTrialsOptions& options) {
  const flop_roll::FlopRollPolicy policy = flop_roll::load_flop_roll_policy(options.policy);
  const std::vector<headless::SensingTrial> trials = build_trials(options, policy);
  const std::filesystem::path out(options.out_dir);
  std::filesystem::create_directories(out);
  coordination::experiments::ProgressPrinter printer(
      stderr, coordination::experiments::is_terminal(stderr));
  const auto results = headless::run_sensing_trials(
      policy, trials, options.threads, [&](std::size_t done, std::size_t total) {
        printer.print(fmt::format("sensing trials {}/{}", done, total));
      });
  printer.finish();
  const headless::SensingReport report =
      headless::write_sensing_report(out, options.policy, trials, results);
  if (report.plot_problem) fmt::print(stderr, "sense trials: gnuplot: {}\n", *report.plot_problem);
  print_summary(report);
  fmt::print("results in {}\n", out.string());
  return kExitOk;
}

}  // namespace

void add_sense_command(CLI::App& app) {
  CLI::App* sense = app.add_subcommand(
      "sense", "The robots' sensors and state estimator (docs/sensing.md, docs/estimation.md)");
  sense->require_subcommand(1);
  auto [command, options] = add_command<SenseTrialsOptions>(
      *sense, "trials",
      "Play a flop_roll policy toward goals in 12 directions with the controller reading the "
      "state estimator (fed by the end caps' sensor models), beside the same trials on the "
      "truth: speed, goals reached, estimate accuracy",
      run_sense_trials);
  command->footer(
      "Variants: truth, truth_sampled, estimated, no_switches, beacons, imu_dead, switch_stuck, "
      "drops, "
      "beacon_lost. Groups: directions (20 m goals: reached), directions_far (100 m: speed). "
      "Writes sensing_trials.csv, estimates.csv, speed.csv, summary.json and sensing.gp "
      "(speed.png, paths.png, orientation.png). Example: icosa sense trials "
      "config/policies/flop_roll.yaml --group "
      "directions_far --variant truth --variant estimated --seeds 1 2 3. Speed per direction "
      "is the variant's mean distance over the truth's mean over the same seeds (starts): flop "
      "and roll is chaotic, a start 0.1 mm off changes a run's distance by up to a quarter.");
  command->add_option("file", options->policy, "policy file (kind: flop_roll)")->required();
  command->add_option("--out", options->out_dir, "output folder (default: runs/sensing)");
  command->add_option("--seeds", options->seeds,
                      "seeds of the sensors' noise and of the start's jitter (default 1 2 3)");
  command
      ->add_option("--start-jitter", options->start_jitter_mm,
                   "each seed moves the start this far sideways, every variant and the truth "
                   "alike, mm (default 1; 0: the truth runs once, from the nominal start)")
      ->check(CLI::NonNegativeNumber);
  command->add_option("--variant", options->variants, "only these variants (repeatable)");
  command->add_option("--group", options->groups,
                      "trial groups: directions, directions_far (repeatable; default directions)");
  command
      ->add_option("--tolerance", options->tolerance_m,
                   "a 20 m goal counts as reached this close, m (default 1)")
      ->check(CLI::PositiveNumber);
  command->add_option("--threads", options->threads, "trials at a time, 0 = all cores (default)");
}

}  // namespace icosa::apps::cli
