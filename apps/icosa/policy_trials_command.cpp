#include "apps/icosa/policy_trials_command.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/icosa/cli_common.hpp"
#include "coordination/experiments/gnuplot_plot.hpp"
#include "coordination/experiments/progress_line.hpp"
#include "coordination/locomotion/flop_roll_trials.hpp"
#include "coordination/locomotion/learning_run.hpp"
#include "sim/config/atomic_file.hpp"
#include "sim/config/config_error.hpp"
#include "sim/world/world_file.hpp"

namespace icosa::cli {
namespace {

struct TrialsOptions {
  std::string policy;
  std::string out_dir;  // default: runs/trials/<policy stem>
  std::size_t runs = 3;
  double tolerance_m = 1.0;
  unsigned threads = 0;
  std::vector<std::string> groups;  // empty: all
};

std::string trials_csv(const std::vector<locomotion::FlopRollTrial>& trials,
                       const std::vector<locomotion::FlopRollTrialResult>& results) {
  std::ostringstream csv;
  csv.precision(8);
  csv << "trial,group,name,value,time_s,gained_toward_goal_m,distance_m,start_distance_to_goal_m,"
         "end_distance_to_goal_m,reached,reached_time_s,waypoints_passed,faces_entered,"
         "infeasible,mean_tension_n,max_tension_n\n";
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const auto& t = trials[i];
    const auto& r = results[i].result;
    csv << i << ',' << t.group << ",\"" << t.name << "\"," << t.value << ',' << t.time_s << ','
        << r.start_distance_to_goal_m - r.end_distance_to_goal_m << ',' << r.outcome.distance_m
        << ',' << r.start_distance_to_goal_m << ',' << r.end_distance_to_goal_m << ','
        << (r.reached ? 1 : 0) << ',' << r.reached_time_s << ',' << r.waypoints_passed << ','
        << r.faces_entered << ',' << (r.outcome.infeasible ? 1 : 0) << ','
        << results[i].mean_tension_n << ',' << results[i].max_tension_n << '\n';
  }
  return csv.str();
}

std::string paths_csv(const std::vector<locomotion::FlopRollTrial>& trials,
                      const std::vector<locomotion::FlopRollTrialResult>& results) {
  std::ostringstream csv;
  csv.precision(7);
  csv << "trial,group,value,time_s,x_m,y_m,z_m\n";
  for (std::size_t i = 0; i < trials.size(); ++i) {
    for (const auto& p : results[i].path) {
      csv << i << ',' << trials[i].group << ',' << trials[i].value << ',' << p.time_s << ',' << p.x
          << ',' << p.y << ',' << p.z << '\n';
    }
  }
  return csv.str();
}

// One figure per trial group (gnuplot stops at a plot without data, so only the groups run).
struct GroupPlot {
  const char* group;
  const char* script;
};
constexpr GroupPlot kPlots[] = {
    {"directions", R"(set output 'directions.png'
set size noratio
set title 'Gained toward the goal in 60 s, by direction (Figure 5.6); 20 m goals: time to reach'
set xlabel 'goal direction from the start heading (deg)'
set ylabel 'm per minute'
set key top right
plot 'trials.csv' using (strcol(2) eq "directions_far" ? $4 : 1/0):6 skip 1 with linespoints title 'gained toward a goal 100 m away', \
     'trials.csv' using (strcol(2) eq "directions" && $10 == 1 ? $4 : 1/0):(20*60/$11) skip 1 with linespoints title '20 m goal: 20 m / time to reach, per minute'
set output 'direction_paths.png'
set title 'Paths toward goals 20 m away in 12 directions (Figure 5.7)'
set xlabel 'x (m)'
set ylabel 'y (m)'
set size ratio -1
plot 'paths.csv' using (strcol(2) eq "directions" ? $5 : 1/0):6 skip 1 with dots notitle
)"},
    {"targets", R"(set output 'targets.png'
set size ratio -1
set title 'Three targets, 20 s each (Figure 5.15)'
set xlabel 'x (m)'
set ylabel 'y (m)'
plot 'paths.csv' using (strcol(2) eq "targets" ? $5 : 1/0):6 skip 1 with lines title 'centre of mass', \
     '-' using 1:2 with points pt 7 ps 2 title 'targets'
15,0
15,15
0,15
e
)"},
    {"impulses", R"(set output 'impulses.png'
set size ratio -1
set title 'Two sideways pushes at 20 s and 40 s (Figure 5.19)'
set xlabel 'x (m)'
set ylabel 'y (m)'
plot 'paths.csv' using (strcol(2) eq "impulses" && $1 == IMPULSE ? $5 : 1/0):6 skip 1 with lines title 'pushed', \
     'paths.csv' using (strcol(2) eq "impulses" && $1 != IMPULSE ? $5 : 1/0):6 skip 1 with lines title 'unpushed'
)"},
    {"noise", R"(set output 'noise_paths.png'
set size ratio -1
set title 'Paths under actuation noise (Figure 5.21)'
set xlabel 'x (m)'
set ylabel 'y (m)'
plot for [n in "0 10 50 100 200"] 'paths.csv' using (strcol(2) eq "noise" && $3 == n ? $5 : 1/0):6 skip 1 with dots title n.' %'
)"},
    {"terrain", R"(set output 'terrain.png'
set size noratio
set title 'Flat ground, a 20 % incline and hills up to 33 % (Figure 5.17): height along the way'
set xlabel 'x (m), the goal straight ahead'
set ylabel 'centre of mass height (m)'
plot for [v in "0 0.2 0.33"] 'paths.csv' using (strcol(2) eq "terrain" && $3 == v ? $5 : 1/0):7 skip 1 with lines title (v eq "0" ? 'flat' : v eq "0.2" ? 'incline 20 %' : 'hills up to 33 %')
)"},
    {"disabled", R"(set output 'disabled.png'
set size noratio
set title 'One motor stopped (Figure 5.20)'
set xlabel 'muscle'
set ylabel 'gained toward the goal in 60 s (m)'
set style fill solid 0.6
plot 'trials.csv' using (strcol(2) eq "disabled" ? $4 : 1/0):6 skip 1 with boxes notitle
)"},
    {"motor_speed", R"(set output 'motor_speed.png'
set size noratio
set title 'Slower motors (Figure 5.18)'
set xlabel 'motor speed (m/s)'
set ylabel 'gained toward the goal in 60 s (m)'
set logscale x
plot 'trials.csv' using (strcol(2) eq "motor_speed" ? $4 : 1/0):6 skip 1 with linespoints notitle
unset logscale x
)"},
};

std::string plot_script(const std::vector<locomotion::FlopRollTrial>& trials,
                        std::size_t impulse_trial) {
  std::string script = "set terminal pngcairo size 1000,700\nset datafile separator ','\n";
  for (const GroupPlot& plot : kPlots) {
    const bool ran = std::any_of(trials.begin(), trials.end(),
                                 [&](const auto& t) { return t.group == plot.group; });
    if (ran) script += plot.script;
  }
  for (std::size_t at; (at = script.find("IMPULSE")) != std::string::npos;) {
    script.replace(at, 7, std::to_string(impulse_trial));
  }
  return script;
}

int run_trials_command(const TrialsOptions& options) {
  const locomotion::FlopRollPolicy policy = locomotion::load_flop_roll_policy(options.policy);
  const sim::TensegrityModel model = sim::load_model_by_name(policy.model);
  try {
    locomotion::check_policy_fits(policy, model);
  } catch (const std::invalid_argument& error) {
    throw config::ConfigError(options.policy + ": " + error.what());
  }
  sim::WorldSpec base;
  base.robots.push_back(locomotion::learning_placement(model));
  std::vector<locomotion::FlopRollTrial> trials;
  for (auto& t : locomotion::chapter5_trials(base, policy, options.runs, options.tolerance_m)) {
    bool wanted = options.groups.empty();
    for (const auto& g : options.groups) wanted = wanted || t.group.rfind(g, 0) == 0;
    if (wanted) trials.push_back(std::move(t));
  }
  if (trials.empty()) throw config::ConfigError("--group: no such trial group");
  const std::filesystem::path out =
      options.out_dir.empty()
          ? std::filesystem::path("runs") / "trials" / std::filesystem::path(options.policy).stem()
          : std::filesystem::path(options.out_dir);
  std::filesystem::create_directories(out);
  coordination::ProgressPrinter printer(stderr, coordination::is_terminal(stderr));
  const auto results = locomotion::run_trials(
      policy, trials, options.threads, 0.25, [&](std::size_t done, std::size_t total) {
        printer.print(fmt::format("trials {}/{}", done, total));
      });
  printer.finish();
  config::write_file_atomically(out / "trials.csv", trials_csv(trials, results));
  config::write_file_atomically(out / "paths.csv", paths_csv(trials, results));
  // Per group: the mean, least and most gained toward the goal per minute.
  nlohmann::ordered_json summary;
  summary["policy_file"] = options.policy;
  std::map<std::string, std::vector<double>> per_minute;
  std::size_t impulse_trial = 0;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const auto& r = results[i].result;
    per_minute[trials[i].group].push_back((r.start_distance_to_goal_m - r.end_distance_to_goal_m) *
                                          60.0 / trials[i].time_s);
    if (trials[i].group == "impulses" && !trials[i].impulses.empty()) impulse_trial = i;
  }
  for (const auto& [group, values] : per_minute) {
    double sum = 0.0, lo = values[0], hi = values[0];
    for (double v : values) {
      sum += v;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    summary["gained_m_per_min"][group] = {{"mean", sum / static_cast<double>(values.size())},
                                          {"min", lo},
                                          {"max", hi},
                                          {"trials", values.size()}};
  }
  for (std::size_t i = 0; i < trials.size(); ++i) {
    if (!results[i].checks) continue;
    const locomotion::PhysicalChecks& c = *results[i].checks;
    summary["physical"][trials[i].group + ": " + trials[i].name] = {
        {"slipping_fraction_of_loaded_contacts", c.slipping_fraction},
        {"slipping_fraction_of_load", c.slipping_load_fraction},
        {"slip_distance_m", c.slip_distance_m},
        {"distance_m", results[i].result.outcome.distance_m},
        {"rod_contact_steps", c.rod_contact_steps},
        {"shaft_contact_steps", c.shaft_contact_steps},
        {"deepest_penetration_m", c.deepest_penetration_m},
        {"time_over_tension_limit_s", c.time_over_limit_s},
        {"max_tension_n", results[i].max_tension_n}};
  }
  config::write_file_atomically(out / "summary.json", summary.dump(2) + "\n");
  config::write_file_atomically(out / "trials.gp", plot_script(trials, impulse_trial));
  if (const auto gnuplot = coordination::find_gnuplot()) {
    coordination::PlotFiles files{out / "trials.csv", out / "trials.gp", out / "directions.png"};
    if (const std::string error = coordination::run_gnuplot(*gnuplot, files); !error.empty()) {
      fmt::print(stderr, "trials: gnuplot: {}\n", error);
    }
  }
  for (const auto& [group, values] : per_minute) {
    const auto& g = summary["gained_m_per_min"][group];
    fmt::print(
        "{:<15} {:>3} trials: gained toward the goal {:6.1f} m/min (min {:.1f}, max {:.1f})\n",
        group, values.size(), g["mean"].get<double>(), g["min"].get<double>(),
        g["max"].get<double>());
  }
  fmt::print("results in {}\n", out.string());
  return kExitOk;
}

}  // namespace

void add_policy_trials_command(CLI::App& policy) {
  auto options = std::make_shared<TrialsOptions>();
  CLI::App* command = policy.add_subcommand(
      "trials",
      "Play a flop_roll policy in the experiments of dissertation 5.3.1-5.3.5: goals in 12 "
      "directions, three consecutive targets, a 20 % incline and 33 % hills, slower motors, two "
      "sideways pushes, each motor stopped, actuation noise 0-200 %");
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
  command->add_option("--group", options->groups,
                      "only these trial groups (directions, targets, terrain, checks, motor_speed, "
                      "impulses, disabled, noise; repeatable)");
  command->callback([options] { run_subcommand([&] { return run_trials_command(*options); }); });
}

}  // namespace icosa::cli
