#include "apps/cli/policy_trials_command.hpp"

#include <fmt/core.h>

#include <filesystem>
#include <memory>

#include "apps/cli/cli_common.hpp"
#include "coordination/experiments/progress_line.hpp"
#include "coordination/locomotion/flop_roll/flop_roll_trials.hpp"
#include "coordination/locomotion/flop_roll/flop_roll_trials_report.hpp"
#include "sim/config/config_error.hpp"

namespace icosa::apps::cli {

namespace flop_roll = coordination::locomotion::flop_roll;
namespace {

struct TrialsOptions {
  std::string policy;
  std::string out_dir;  // default: runs/trials/<policy stem>
  std::size_t runs = 3;
  double tolerance_m = 1.0;
  unsigned threads = 0;
  std::vector<std::string> groups;  // empty: all
  std::string model_overrides;      // YAML, as in world files
};

int run_trials_command(const TrialsOptions& options) {
  const flop_roll::FlopRollPolicy policy = flop_roll::load_flop_roll_policy(options.policy);
  const std::vector<flop_roll::FlopRollTrial> trials =
      flop_roll::chapter5_trials_of(options.policy, policy, options.runs, options.tolerance_m,
                                    options.groups, options.model_overrides);
  const std::filesystem::path out =
      options.out_dir.empty()
          ? std::filesystem::path("runs") / "trials" / std::filesystem::path(options.policy).stem()
          : std::filesystem::path(options.out_dir);
  std::filesystem::create_directories(out);
  coordination::experiments::ProgressPrinter printer(
      stderr, coordination::experiments::is_terminal(stderr));
  const auto results = flop_roll::run_trials(
      policy, trials, options.threads, 0.25, [&](std::size_t done, std::size_t total) {
        printer.print(fmt::format("trials {}/{}", done, total));
      });
  printer.finish();
  const flop_roll::TrialsReport report =
      flop_roll::write_trials_report(out, options.policy, trials, results);
  if (report.plot_problem) fmt::print(stderr, "trials: gnuplot: {}\n", *report.plot_problem);
  for (const flop_roll::GroupGain& g : report.gains) {
    fmt::print(
        "{:<15} {:>3} trials: gained toward the goal {:6.1f} m/min (min {:.1f}, max {:.1f})\n",
        g.group, g.trials, g.mean_m_per_min, g.min_m_per_min, g.max_m_per_min);
  }
  if (report.energy) {
    fmt::print(
        "directions_far  energy: motor work {:.1f} J/m, electrical {:.1f} J/m; {:.1f} km "
        "on one charge of every end cap\n",
        report.energy->motor_work_j_per_m, report.energy->electrical_j_per_m,
        report.energy->range_km);
  }
  for (const flop_roll::PathFollowing& p : report.paths) {
    fmt::print(
        "path            {}: cross-track {:.2f} m mean, {:.2f} m max; {} of {} waypoints{}\n",
        p.name, p.cross_track.mean_m, p.cross_track.max_m, p.waypoints_passed, p.waypoints,
        p.reached ? fmt::format(", reached at {:.1f} s", p.reached_time_s) : "");
  }
  fmt::print("results in {}\n", out.string());
  return kExitOk;
}

}  // namespace

void add_policy_trials_command(CLI::App& policy) {
  auto [command, options] = add_command<TrialsOptions>(
      policy, "trials",
      "Play a flop_roll policy in the experiments of dissertation 5.3.1-5.3.5: goals in 12 "
      "directions, three consecutive targets, a 20 % incline and 33 % hills, slower motors, two "
      "sideways pushes, each motor stopped, actuation noise 0-200 %",
      run_trials_command);
  command->footer(
      "Writes trials.csv (one row per trial), paths.csv (centre of mass every 0.25 s), "
      "summary.json and trials.gp (directions.png, direction_paths.png, targets.png, "
      "impulses.png, noise_paths.png, terrain.png, disabled.png, motor_speed.png with "
      "gnuplot). Example: "
      "icosa policy trials config/policies/flop_roll.yaml");
  command->add_option("file", options->policy, "policy file (kind: flop_roll)")->required();
  command->add_option("--out", options->out_dir, "output folder (default: runs/trials/<stem>)");
  command->add_option("--runs", options->runs, "noise draws per noise level (default 3)")
      ->check(CLI::PositiveNumber);
  command
      ->add_option("--tolerance", options->tolerance_m,
                   "a 20 m goal counts as reached this close, m (default 1)")
      ->check(CLI::PositiveNumber);
  command->add_option("--threads", options->threads, "trials at a time, 0 = all cores (default)");
  command->add_option("--model-overrides", options->model_overrides,
                      "the robot changed as a world file's model_overrides, in YAML, e.g. "
                      "'{contact: {friction_at: surface, static_friction: 0.5, "
                      "dynamic_friction: 0.5}}' (Bullet-like contact)");
  command->add_option(
      "--group", options->groups,
      "only these trial groups (directions, targets, path, terrain, checks, motor_speed, "
      "impulses, disabled, noise; repeatable)");
}

}  // namespace icosa::apps::cli
