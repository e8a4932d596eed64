#include "apps/cli/policy_command.hpp"

#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/cli/cli_common.hpp"
#include "apps/cli/policy_trials_command.hpp"
#include "coordination/experiments/gnuplot_plot.hpp"
#include "coordination/locomotion/openloop/openloop_experiment.hpp"
#include "coordination/locomotion/openloop/openloop_policy.hpp"
#include "coordination/locomotion/openloop/policy_analysis.hpp"
#include "sim/config/atomic_file.hpp"
#include "sim/config/config_error.hpp"
#include "sim/world/world_file.hpp"

namespace icosa::apps::cli {

namespace openloop = coordination::locomotion::openloop;
namespace {

struct AnalyzeOptions {
  std::string policy;
  std::string world_file;  // one robot; default: the policy's model where learning starts
  std::string out_dir;     // default: runs/analysis/<policy stem>
  double time_s = 60.0;
  double sample_period_s = 0.05;
  std::size_t runs = 10;
  bool episode_only = false;  // the sampled episode alone: no disabled muscles, no robustness
};

sim::world::WorldSpec world_for(const AnalyzeOptions& options,
                                const openloop::OpenLoopPolicy& policy) {
  if (!options.world_file.empty()) {
    sim::world::WorldSpec spec = sim::world::load_world(options.world_file);
    if (spec.robots.size() != 1) {
      throw sim::config::ConfigError(options.world_file +
                                     ": the analysis plays one robot; the file has " +
                                     std::to_string(spec.robots.size()));
    }
    return spec;
  }
  sim::world::WorldSpec spec;
  spec.robots.push_back(
      coordination::locomotion::learning_placement(sim::world::load_model_by_name(policy.model)));
  return spec;
}

std::string muscles_csv(const openloop::PolicyAnalysis& a,
                        const std::vector<coordination::locomotion::TeamOutcome>& disabled,
                        const std::vector<coordination::locomotion::TeamOutcome>& cut) {
  std::ostringstream csv;
  csv.precision(8);
  csv << "muscle,signal_min_m,signal_max_m,signal_mean_m,mean_rest_length_m,mean_length_m,"
         "mean_tension_n,max_tension_n,mean_motor_power_w,motor_stopped_distance_m,"
         "motor_stopped_infeasible,cable_cut_distance_m\n";
  for (std::size_t m = 0; m < a.muscles.size(); ++m) {
    const auto& p = a.muscles[m];
    csv << m << ',' << p.signal_min_m << ',' << p.signal_max_m << ',' << p.signal_mean_m << ','
        << p.mean_rest_length_m << ',' << p.mean_length_m << ',' << p.mean_tension_n << ','
        << p.max_tension_n << ',' << p.mean_motor_power_w << ',';
    if (disabled.empty()) {  // --episode-only: not played
      csv << ",,\n";
      continue;
    }
    csv << disabled[m].distance_m << ',' << (disabled[m].infeasible ? 1 : 0) << ','
        << cut[m].distance_m << '\n';
  }
  return csv.str();
}

std::string timeline_csv(const openloop::PolicyAnalysis& a) {
  std::ostringstream csv;
  csv.precision(8);
  csv << "time_s,mean_rest_length_m,mean_length_m,mean_tension_n,max_tension_n,kinetic_j,"
         "elastic_j,motor_power_w,speed_m_s\n";
  for (const auto& s : a.timeline) {
    csv << s.time_s << ',' << s.mean_rest_length_m << ',' << s.mean_length_m << ','
        << s.mean_tension_n << ',' << s.max_tension_n << ',' << s.kinetic_j << ',' << s.elastic_j
        << ',' << s.motor_power_w << ',' << s.speed_m_s << '\n';
  }
  return csv.str();
}

std::string robustness_csv(const std::vector<openloop::RobustnessResult>& results) {
  std::ostringstream csv;
  csv.precision(8);
  csv << "condition,noise_percent,incline_grade,step_s,runs,mean_m,min_m,max_m,infeasible_runs,"
         "flat_same_turn_m\n";
  for (const auto& r : results) {
    std::size_t infeasible = 0;
    for (const auto& o : r.runs) infeasible += o.infeasible ? 1 : 0;
    csv << r.condition.name << ',' << r.condition.noise_percent << ',' << r.condition.incline_grade
        << ',' << r.condition.step_s << ',' << r.runs.size() << ',' << r.mean_m << ',' << r.min_m
        << ',' << r.max_m << ',' << infeasible << ',';
    if (r.condition.incline_grade != 0.0) csv << r.flat_same_turn_m;  // else not applicable
    csv << '\n';
  }
  return csv.str();
}

// Figures 4.6/4.7a (signal ranges, rest against actual lengths), 4.7b-e (tension, energy,
// power over time) and 4.9 (a muscle disabled), as one editable gnuplot script.
const char* kPlotScript = R"(set terminal pngcairo size 1000,700
set datafile separator ','
set key top left
set output 'muscles.png'
set multiplot layout 2,1
set title 'signal range (bars), mean signal, mean rest and mean actual length per muscle'
set xlabel 'muscle'
set ylabel 'length (m)'
set xrange [-1:24]
plot 'muscles.csv' using 1:4:2:3 skip 1 with yerrorbars title 'signal min-mean-max', \
     '' using 1:5 skip 1 with points pt 7 title 'mean rest length', \
     '' using 1:6 skip 1 with points pt 5 title 'mean actual length'
set title 'distance with one muscle disabled from the start (Figure 4.9)'
set ylabel 'distance in the episode (m)'
set style fill solid 0.6
set boxwidth 0.4
plot 'muscles.csv' using ($1-0.2):10 skip 1 with boxes title 'its motor stopped', \
     '' using ($1+0.2):12 skip 1 with boxes title 'its cable cut', \
     INTACT with lines lw 2 title 'no muscle disabled'
unset multiplot
set output 'timeline.png'
set xrange [*:*]
set multiplot layout 3,1
set xlabel 'time (s)'
set title 'tension (Figure 4.7b)'
set ylabel 'N'
plot 'timeline.csv' using 1:4 skip 1 with lines title 'mean', '' using 1:5 skip 1 with lines title 'max'
set title 'energy (Figures 4.7c-d)'
set ylabel 'J'
plot 'timeline.csv' using 1:6 skip 1 with lines title 'kinetic', '' using 1:7 skip 1 with lines title 'elastic'
set title 'motor power, all motors (Figure 4.7e)'
set ylabel 'W'
plot 'timeline.csv' using 1:8 skip 1 with lines title 'reeling in against tension'
unset multiplot
)";

// Everything the analysis plays: one sampled episode, every muscle disabled in turn (motor
// stopped; cable cut) and the robustness conditions (with --episode-only the episode alone:
// `disabled`, `cut` and `robust` stay empty).
struct AnalysisResults {
  openloop::PolicyAnalysis analysis;
  std::vector<coordination::locomotion::TeamOutcome> disabled, cut;
  std::vector<openloop::RobustnessResult> robust;
};

AnalysisResults run_analyses(const AnalyzeOptions& options, const sim::world::WorldSpec& world,
                             const openloop::OpenLoopPolicy& policy) {
  const auto stage = [](const std::string& what) { fmt::print(stderr, "analyze: {}\n", what); };
  AnalysisResults results;
  stage(fmt::format("one {:.0f} s episode, sampled every {} s", options.time_s,
                    options.sample_period_s));
  results.analysis =
      openloop::analyse_policy(world, policy, options.time_s, options.sample_period_s);
  if (options.episode_only) return results;
  stage(fmt::format("2 x {} episodes, one muscle disabled in each (motor stopped; cable cut)",
                    policy.signals.size()));
  results.disabled = openloop::disabled_muscle_outcomes(world, policy, options.time_s);
  results.cut = openloop::disabled_muscle_outcomes(world, policy, options.time_s,
                                                   openloop::MuscleFailure::cable_cut);
  stage(fmt::format(
      "robustness: noise 10 % and 30 % ({} draws each), 5 % incline up and down, half the step",
      options.runs));
  results.robust = openloop::robustness(world, policy, options.time_s,
                                        openloop::standard_conditions(options.runs));
  return results;
}

// The summary's load figures: mean and max tension over the timeline, mean motor power per
// muscle.
struct LoadFigures {
  double mean_tension_n = 0.0, max_tension_n = 0.0, mean_power_w = 0.0;
};

LoadFigures load_figures(const openloop::PolicyAnalysis& analysis) {
  LoadFigures f;
  for (const auto& s : analysis.timeline) {
    f.mean_tension_n += s.mean_tension_n / static_cast<double>(analysis.timeline.size());
    f.max_tension_n = std::max(f.max_tension_n, s.max_tension_n);
  }
  for (const auto& m : analysis.muscles) {
    f.mean_power_w += m.mean_motor_power_w / static_cast<double>(analysis.muscles.size());
  }
  return f;
}

nlohmann::ordered_json summary_json(const AnalyzeOptions& options, const AnalysisResults& results,
                                    const LoadFigures& load) {
  nlohmann::ordered_json summary;
  summary["policy_file"] = options.policy;
  summary["time_s"] = options.time_s;
  summary["distance_m"] = results.analysis.outcome.distance_m;
  summary["infeasible"] = results.analysis.outcome.infeasible;
  summary["mean_tension_n"] = load.mean_tension_n;
  summary["max_tension_n"] = load.max_tension_n;
  summary["mean_motor_power_per_muscle_w"] = load.mean_power_w;
  for (const auto& r : results.robust) summary["robustness"][r.condition.name] = r.mean_m;
  summary["physical"] = coordination::locomotion::to_json(results.analysis.checks);
  return summary;
}

// analysis.gp, with the intact policy's distance, and its PNGs where gnuplot is installed.
void write_plots(const std::filesystem::path& out, double intact_distance_m) {
  std::string script = kPlotScript;
  script.replace(script.find("INTACT"), 6, fmt::format("{:.6f}", intact_distance_m));
  sim::config::write_file_atomically(out / "analysis.gp", script);
  if (const auto gnuplot = coordination::experiments::find_gnuplot()) {
    coordination::experiments::PlotFiles files{out / "muscles.csv", out / "analysis.gp",
                                               out / "muscles.png"};
    if (const std::string error = coordination::experiments::run_gnuplot(*gnuplot, files);
        !error.empty()) {
      fmt::print(stderr, "analyze: gnuplot: {}\n", error);
    }
  }
}

void print_summary(const AnalyzeOptions& options, const AnalysisResults& results,
                   const LoadFigures& load, const std::filesystem::path& out) {
  const coordination::locomotion::PhysicalChecks& c = results.analysis.checks;
  fmt::print(
      "distance {:.3f} m in {:.0f} s{}; mean tension {:.1f} N, max {:.1f} N; motor power "
      "{:.2f} W per muscle; loaded rod ends slipping {:.1f}% of the time ({:.1f}% of the load), "
      "sliding {:.2f} m in all; results in {}\n",
      results.analysis.outcome.distance_m, options.time_s,
      results.analysis.outcome.infeasible ? " (infeasible)" : "", load.mean_tension_n,
      load.max_tension_n, load.mean_power_w, 100.0 * c.slipping_fraction,
      100.0 * c.slipping_load_fraction, c.slip_distance_m, out.string());
}

int analyze(const AnalyzeOptions& options) {
  const openloop::OpenLoopPolicy policy = openloop::load_openloop_policy(options.policy);
  const sim::world::WorldSpec world = world_for(options, policy);
  const std::filesystem::path out = options.out_dir.empty()
                                        ? std::filesystem::path("runs") / "analysis" /
                                              std::filesystem::path(options.policy).stem()
                                        : std::filesystem::path(options.out_dir);
  std::filesystem::create_directories(out);
  try {
    const AnalysisResults results = run_analyses(options, world, policy);
    sim::config::write_file_atomically(
        out / "muscles.csv", muscles_csv(results.analysis, results.disabled, results.cut));
    sim::config::write_file_atomically(out / "timeline.csv", timeline_csv(results.analysis));
    sim::config::write_file_atomically(out / "robustness.csv", robustness_csv(results.robust));
    const LoadFigures load = load_figures(results.analysis);
    sim::config::write_file_atomically(out / "summary.json",
                                       summary_json(options, results, load).dump(2) + "\n");
    write_plots(out, results.analysis.outcome.distance_m);
    print_summary(options, results, load, out);
  } catch (const std::invalid_argument& error) {
    throw sim::config::ConfigError(options.policy + ": " + error.what());
  }
  return kExitOk;
}

}  // namespace

void add_policy_command(CLI::App& app) {
  CLI::App* policy = app.add_subcommand("policy", "Inspect learned policies");
  policy->require_subcommand(1);
  auto [analyze_command, options] = add_command<AnalyzeOptions>(
      *policy, "analyze",
      "Play an open-loop policy and report what it does (dissertation 4.4-4.5): per-muscle "
      "signal ranges, rest against actual lengths, tensions, energy and motor power over time, "
      "the distance with each muscle disabled (Figure 4.9), and robustness to 10 %/30 % "
      "actuation noise and a 5 % incline",
      analyze);
  analyze_command->footer(
      "Writes muscles.csv, timeline.csv, robustness.csv, summary.json and analysis.gp "
      "(muscles.png, timeline.png with gnuplot). Example: icosa policy analyze "
      "config/policies/openloop_roll.yaml");
  analyze_command->add_option("file", options->policy, "policy file (kind: openloop)")->required();
  analyze_command->add_option("--world", options->world_file,
                              "world file with one robot (default: the policy's model, started "
                              "as in learning)");
  analyze_command->add_option("--out", options->out_dir,
                              "output folder (default: runs/analysis/<policy stem>)");
  analyze_command->add_option("--time", options->time_s, "episode length, s (default 60)")
      ->check(positive());
  analyze_command
      ->add_option("--sample-period", options->sample_period_s,
                   "timeline sample period, s (default 0.05)")
      ->check(positive());
  analyze_command->add_option("--runs", options->runs, "noise draws per noise level (default 10)")
      ->check(CLI::PositiveNumber);
  analyze_command->add_flag(
      "--episode-only", options->episode_only,
      "play the sampled episode alone (its timeline, muscle profiles, distance and physical "
      "checks), not the episodes with one muscle disabled nor the robustness runs: "
      "muscles.csv leaves their columns empty, robustness.csv is its header");
  add_policy_trials_command(*policy);
}

}  // namespace icosa::apps::cli
