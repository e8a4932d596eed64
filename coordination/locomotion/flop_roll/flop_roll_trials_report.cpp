#include "coordination/locomotion/flop_roll/flop_roll_trials_report.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <sstream>

#include "coordination/experiments/gnuplot_run.hpp"
#include "coordination/experiments/gnuplot_script.hpp"
#include "sim/config/atomic_file.hpp"

namespace icosa::coordination::locomotion::flop_roll {
namespace {

using experiments::GnuplotScript;
using experiments::PlotSeries;

double gained_m(const FlopRollResult& r) {
  return r.start_distance_to_goal_m - r.end_distance_to_goal_m;
}

// The last pushed trial: the one the impulses figure draws as "pushed".
std::size_t impulse_trial_of(const std::vector<FlopRollTrial>& trials) {
  std::size_t impulse_trial = 0;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    if (trials[i].group == "impulses" && !trials[i].impulses.empty()) impulse_trial = i;
  }
  return impulse_trial;
}

// A figure's first lines: its file, aspect, title and axes.
GnuplotScript& figure(GnuplotScript& gp, const std::string& png, const char* size,
                      const std::string& title, const std::string& x, const std::string& y) {
  return gp.output(png)
      .set(size)
      .set_text("title", title)
      .set_text("xlabel", x)
      .set_text("ylabel", y);
}

void directions_figures(GnuplotScript& gp, std::size_t) {
  figure(gp, "directions.png", "size noratio",
         "Gained toward the goal in 60 s, by direction (Figure 5.6); 20 m goals: time to reach",
         "goal direction from the start heading (deg)", "m per minute")
      .set("key top right")
      .plot({PlotSeries::file("trials.csv",
                              R"(using (strcol(2) eq "directions_far" ? $4 : 1/0):6 skip 1 )"
                              "with linespoints")
                 .titled("gained toward a goal 100 m away"),
             PlotSeries::file("trials.csv",
                              R"(using (strcol(2) eq "directions" && $10 == 1 ? $4 : 1/0):)"
                              "(20*60/$11) skip 1 with linespoints")
                 .titled("20 m goal: 20 m / time to reach, per minute")});
  gp.output("direction_paths.png")
      .set_text("title", "Paths toward goals 20 m away in 12 directions (Figure 5.7)")
      .set_text("xlabel", "x (m)")
      .set_text("ylabel", "y (m)")
      .set("size ratio -1")
      .plot({PlotSeries::file(
          "paths.csv", R"(using (strcol(2) eq "directions" ? $5 : 1/0):6 skip 1 with dots)")});
}

void targets_figure(GnuplotScript& gp, std::size_t) {
  figure(gp, "targets.png", "size ratio -1", "Three targets, 20 s each (Figure 5.15)", "x (m)",
         "y (m)")
      .plot({PlotSeries::file("paths.csv",
                              R"(using (strcol(2) eq "targets" ? $5 : 1/0):6 skip 1 with lines)")
                 .titled("centre of mass"),
             PlotSeries::rows({"15,0", "15,15", "0,15"}, "using 1:2 with points pt 7 ps 2")
                 .titled("targets")});
}

void impulses_figure(GnuplotScript& gp, std::size_t impulse_trial) {
  const std::string trial = std::to_string(impulse_trial);
  figure(gp, "impulses.png", "size ratio -1", "Two sideways pushes at 20 s and 40 s (Figure 5.19)",
         "x (m)", "y (m)")
      .plot({PlotSeries::file("paths.csv", R"(using (strcol(2) eq "impulses" && $1 == )" + trial +
                                               " ? $5 : 1/0):6 skip 1 with lines")
                 .titled("pushed"),
             PlotSeries::file("paths.csv", R"(using (strcol(2) eq "impulses" && $1 != )" + trial +
                                               " ? $5 : 1/0):6 skip 1 with lines")
                 .titled("unpushed")});
}

void noise_figure(GnuplotScript& gp, std::size_t) {
  figure(gp, "noise_paths.png", "size ratio -1", "Paths under actuation noise (Figure 5.21)",
         "x (m)", "y (m)")
      .plot({PlotSeries::file("paths.csv",
                              R"(using (strcol(2) eq "noise" && $3 == n ? $5 : 1/0):6 skip 1 )"
                              "with dots")
                 .for_each(R"([n in "0 10 50 100 200"])")
                 .titled_by("n.' %'")});
}

void terrain_figure(GnuplotScript& gp, std::size_t) {
  figure(gp, "terrain.png", "size noratio",
         "Flat ground, a 20 % incline and hills up to 33 % (Figure 5.17): height along the way",
         "x (m), the goal straight ahead", "centre of mass height (m)")
      .plot({PlotSeries::file("paths.csv",
                              R"(using (strcol(2) eq "terrain" && $3 == v ? $5 : 1/0):7 skip 1 )"
                              "with lines")
                 .for_each(R"([v in "0 0.2 0.33"])")
                 .titled_by(R"((v eq "0" ? 'flat' : v eq "0.2" ? 'incline 20 %' : )"
                            "'hills up to 33 %')")});
}

void disabled_figure(GnuplotScript& gp, std::size_t) {
  figure(gp, "disabled.png", "size noratio", "One motor stopped (Figure 5.20)", "muscle",
         "gained toward the goal in 60 s (m)")
      .set("style fill solid 0.6")
      .plot({PlotSeries::file(
          "trials.csv", R"(using (strcol(2) eq "disabled" ? $4 : 1/0):6 skip 1 with boxes)")});
}

void motor_speed_figure(GnuplotScript& gp, std::size_t) {
  figure(gp, "motor_speed.png", "size noratio", "Slower motors (Figure 5.18)", "motor speed (m/s)",
         "gained toward the goal in 60 s (m)")
      .set("logscale x")
      .plot({PlotSeries::file(
          "trials.csv",
          R"(using (strcol(2) eq "motor_speed" ? $4 : 1/0):6 skip 1 with linespoints)")})
      .unset("logscale x");
}

// One entry per trial group (gnuplot stops at a plot without data, so only the groups run).
struct GroupFigures {
  const char* group;
  const char* first_png;  // the first picture it draws
  void (*add)(GnuplotScript&, std::size_t impulse_trial);
};
constexpr GroupFigures kFigures[] = {
    {"directions", "directions.png", directions_figures},
    {"targets", "targets.png", targets_figure},
    {"impulses", "impulses.png", impulses_figure},
    {"noise", "noise_paths.png", noise_figure},
    {"terrain", "terrain.png", terrain_figure},
    {"disabled", "disabled.png", disabled_figure},
    {"motor_speed", "motor_speed.png", motor_speed_figure},
};

bool group_ran(const std::vector<FlopRollTrial>& trials, const char* group) {
  return std::any_of(trials.begin(), trials.end(), [&](const auto& t) { return t.group == group; });
}

nlohmann::ordered_json physical_json(const PhysicalChecks& c, const FlopRollTrialResult& r) {
  return {{"slipping_fraction_of_loaded_contacts", c.slipping_fraction},
          {"slipping_fraction_of_load", c.slipping_load_fraction},
          {"slip_distance_m", c.slip_distance_m},
          {"distance_m", r.result.outcome.distance_m},
          {"rod_contact_steps", c.rod_contact_steps},
          {"shaft_contact_steps", c.shaft_contact_steps},
          {"deepest_penetration_m", c.deepest_penetration_m},
          {"time_over_tension_limit_s", c.time_over_limit_s},
          {"max_tension_n", r.max_tension_n}};
}

}  // namespace

std::vector<GroupGain> gained_per_minute(const std::vector<FlopRollTrial>& trials,
                                         const std::vector<FlopRollTrialResult>& results) {
  std::map<std::string, std::vector<double>> per_minute;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    per_minute[trials[i].group].push_back(gained_m(results[i].result) * 60.0 / trials[i].time_s);
  }
  std::vector<GroupGain> gains;
  for (const auto& [group, values] : per_minute) {
    double sum = 0.0, lo = values[0], hi = values[0];
    for (double v : values) {
      sum += v;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    gains.push_back({group, values.size(), sum / static_cast<double>(values.size()), lo, hi});
  }
  return gains;
}

std::string trials_csv(const std::vector<FlopRollTrial>& trials,
                       const std::vector<FlopRollTrialResult>& results) {
  std::ostringstream csv;
  csv.precision(8);
  csv << "trial,group,name,value,time_s,gained_toward_goal_m,distance_m,start_distance_to_goal_m,"
         "end_distance_to_goal_m,reached,reached_time_s,waypoints_passed,faces_entered,"
         "infeasible,mean_tension_n,max_tension_n,motor_work_j,electrical_j,"
         "electrical_j_per_m\n";
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const auto& t = trials[i];
    const auto& r = results[i].result;
    csv << i << ',' << t.group << ",\"" << t.name << "\"," << t.value << ',' << t.time_s << ','
        << gained_m(r) << ',' << r.outcome.distance_m << ',' << r.start_distance_to_goal_m << ','
        << r.end_distance_to_goal_m << ',' << (r.reached ? 1 : 0) << ',' << r.reached_time_s << ','
        << r.waypoints_passed << ',' << r.faces_entered << ',' << (r.outcome.infeasible ? 1 : 0)
        << ',' << results[i].mean_tension_n << ',' << results[i].max_tension_n << ','
        << results[i].motor_work_j << ',' << results[i].electrical_j << ','
        << (r.outcome.distance_m > 0.0 ? results[i].electrical_j / r.outcome.distance_m : 0.0)
        << '\n';
  }
  return csv.str();
}

std::string paths_csv(const std::vector<FlopRollTrial>& trials,
                      const std::vector<FlopRollTrialResult>& results) {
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

std::optional<GroupEnergy> energy_of(const std::vector<FlopRollTrial>& trials,
                                     const std::vector<FlopRollTrialResult>& results,
                                     const std::string& group) {
  double motor = 0.0, electrical = 0.0, metres = 0.0;
  GroupEnergy out;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    if (trials[i].group != group) continue;
    motor += results[i].motor_work_j;
    electrical += results[i].electrical_j;
    metres += results[i].result.outcome.distance_m;
    out.battery_capacity_j = results[i].battery_capacity_j;
  }
  if (metres <= 0.0 || electrical <= 0.0) return std::nullopt;
  out.motor_work_j_per_m = motor / metres;
  out.electrical_j_per_m = electrical / metres;
  out.range_km = out.battery_capacity_j / out.electrical_j_per_m / 1000.0;
  return out;
}

std::vector<PathFollowing> path_following(const std::vector<FlopRollTrial>& trials,
                                          const std::vector<FlopRollTrialResult>& results) {
  std::vector<PathFollowing> out;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    if (trials[i].group != "path") continue;
    const FlopRollResult& r = results[i].result;
    std::vector<sim::geometry::Vec3> polyline{trials[i].world.robots.at(0).position_m};
    for (const auto& w : trials[i].route.waypoints) polyline.push_back(w.goal_m);
    std::vector<sim::geometry::Vec3> positions;
    for (const PathPoint& p : results[i].path) {
      if (r.reached && p.time_s > r.reached_time_s) break;
      positions.push_back({p.x, p.y, p.z});
    }
    out.push_back(PathFollowing{trials[i].name, cross_track(polyline, positions),
                                trials[i].route.waypoints.size(), r.waypoints_passed, r.reached,
                                r.reached_time_s});
  }
  return out;
}

nlohmann::ordered_json trials_summary(const std::string& policy_file,
                                      const std::vector<FlopRollTrial>& trials,
                                      const std::vector<FlopRollTrialResult>& results) {
  nlohmann::ordered_json summary;
  summary["policy_file"] = policy_file;
  for (const GroupGain& g : gained_per_minute(trials, results)) {
    summary["gained_m_per_min"][g.group] = {{"mean", g.mean_m_per_min},
                                            {"min", g.min_m_per_min},
                                            {"max", g.max_m_per_min},
                                            {"trials", g.trials}};
  }
  if (const auto energy = energy_of(trials, results, "directions_far")) {
    summary["energy"]["directions_far"] = {{"motor_work_j_per_m", energy->motor_work_j_per_m},
                                           {"electrical_j_per_m", energy->electrical_j_per_m},
                                           {"battery_capacity_j", energy->battery_capacity_j},
                                           {"range_km", energy->range_km}};
  }
  for (const PathFollowing& p : path_following(trials, results)) {
    summary["path_following"][p.name] = {{"cross_track_mean_m", p.cross_track.mean_m},
                                         {"cross_track_max_m", p.cross_track.max_m},
                                         {"waypoints", p.waypoints},
                                         {"waypoints_passed", p.waypoints_passed},
                                         {"reached", p.reached},
                                         {"reached_time_s", p.reached_time_s}};
  }
  for (std::size_t i = 0; i < trials.size(); ++i) {
    if (!results[i].checks) continue;
    summary["physical"][trials[i].group + ": " + trials[i].name] =
        physical_json(*results[i].checks, results[i]);
  }
  return summary;
}

std::string trials_plot_script(const std::vector<FlopRollTrial>& trials) {
  GnuplotScript gp;
  gp.png_terminal(1000, 700).set("datafile separator ','");
  const std::size_t impulse_trial = impulse_trial_of(trials);
  for (const GroupFigures& figures : kFigures) {
    if (group_ran(trials, figures.group)) figures.add(gp, impulse_trial);
  }
  return gp.text();
}

TrialsReport write_trials_report(const std::filesystem::path& out, const std::string& policy_file,
                                 const std::vector<FlopRollTrial>& trials,
                                 const std::vector<FlopRollTrialResult>& results) {
  sim::config::write_file_atomically(out / "trials.csv", trials_csv(trials, results));
  sim::config::write_file_atomically(out / "paths.csv", paths_csv(trials, results));
  sim::config::write_file_atomically(out / "summary.json",
                                     trials_summary(policy_file, trials, results).dump(2) + "\n");
  TrialsReport report;
  report.gains = gained_per_minute(trials, results);
  report.energy = energy_of(trials, results, "directions_far");
  report.paths = path_following(trials, results);
  const std::string script = trials_plot_script(trials);
  // The first figure the script draws tells whether gnuplot succeeded; without one (only
  // the checks ran) there is nothing to draw.
  const auto first =
      std::find_if(std::begin(kFigures), std::end(kFigures),
                   [&](const GroupFigures& f) { return group_ran(trials, f.group); });
  if (first == std::end(kFigures)) {
    sim::config::write_file_atomically(out / "trials.gp", script);
    return report;
  }
  const experiments::PlotFiles files{out / "trials.csv", out / "trials.gp", out / first->first_png};
  if (auto problem = experiments::draw_plot(files, script); problem && !problem->empty()) {
    report.plot_problem = std::move(problem);
  }
  return report;
}

}  // namespace icosa::coordination::locomotion::flop_roll
