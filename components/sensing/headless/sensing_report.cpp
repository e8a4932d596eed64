#include "components/sensing/headless/sensing_report.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>

#include "coordination/experiments/gnuplot_run.hpp"
#include "coordination/experiments/gnuplot_script.hpp"
#include "sim/config/atomic_file.hpp"

namespace icosa::components::sensing::headless {
namespace {

constexpr const char* kSpeedGroup = "directions_far";
constexpr const char* kGoalGroup = "directions";

using TrialKey = std::pair<std::string, std::string>;  // group, name

TrialKey key_of(const SensingTrial& t) { return {t.roll.group, t.roll.name}; }

std::string trials_csv(const std::vector<SensingTrial>& trials,
                       const std::vector<SensingTrialResult>& results) {
  std::string csv =
      "variant,seed,group,trial,value,gained_m,reached,reached_time_s,samples,settled_samples,"
      "base_face_right,orientation_rms_deg,orientation_max_deg,position_rms_m,"
      "position_end_error_m,rolled_m,drift_fraction\n";
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const auto& r = results[i].roll.result;
    const auto& a = results[i].accuracy;
    csv += fmt::format("{},{},{},{},{},{:.4f},{},{:.2f}", trials[i].variant, trials[i].seed,
                       trials[i].roll.group, trials[i].roll.name, trials[i].roll.value,
                       r.outcome.score_m, r.reached ? 1 : 0, r.reached_time_s);
    csv += a ? fmt::format(",{},{},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.3f},{:.5f}\n", a->samples,
                           a->settled_samples, a->base_face_right, a->orientation_rms_deg,
                           a->orientation_max_deg, a->position_rms_m, a->position_end_error_m,
                           a->rolled_m, a->drift_fraction())
             : std::string(",,,,,,,,,\n");
  }
  return csv;
}

std::string estimates_csv(const std::vector<SensingTrial>& trials,
                          const std::vector<SensingTrialResult>& results) {
  std::string csv =
      "variant,group,value,time_s,true_x_m,true_y_m,estimated_x_m,estimated_y_m,"
      "orientation_error_deg,position_error_m,settled,base_face_right\n";
  std::uint64_t first_seed = ~0ull;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    if (!results[i].samples.empty()) first_seed = std::min(first_seed, trials[i].seed);
  }
  for (std::size_t i = 0; i < trials.size(); ++i) {
    if (trials[i].seed != first_seed) continue;
    for (const AccuracySample& s : results[i].samples) {
      csv += fmt::format("{},{},{},{:.2f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{},{}\n",
                         trials[i].variant, trials[i].roll.group, trials[i].roll.value, s.time_s,
                         s.true_position_m.x, s.true_position_m.y, s.estimated_position_m.x,
                         s.estimated_position_m.y, s.orientation_error_rad * 57.29577951308232,
                         s.position_error_m, s.settled ? 1 : 0, s.base_face_right ? 1 : 0);
    }
  }
  return csv;
}

// The truth's result of each trial, by group and name.
std::map<TrialKey, const SensingTrialResult*> truth_by_trial(
    const std::vector<SensingTrial>& trials, const std::vector<SensingTrialResult>& results) {
  std::map<TrialKey, const SensingTrialResult*> out;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    if (trials[i].variant == "truth") out[key_of(trials[i])] = &results[i];
  }
  return out;
}

VariantSummary summarise(const std::string& variant, const std::vector<SensingTrial>& trials,
                         const std::vector<SensingTrialResult>& results,
                         const std::map<TrialKey, const SensingTrialResult*>& truth) {
  VariantSummary out;
  out.variant = variant;
  std::map<TrialKey, std::vector<double>> ratios;
  std::vector<EstimationAccuracy> accuracies;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    if (trials[i].variant != variant) continue;
    ++out.trials;
    const auto reference = truth.find(key_of(trials[i]));
    const auto& result = results[i].roll.result;
    if (results[i].accuracy) accuracies.push_back(*results[i].accuracy);
    if (reference == truth.end()) continue;
    const auto& truth_result = reference->second->roll.result;
    if (trials[i].roll.group == kSpeedGroup && truth_result.outcome.score_m > 0.0) {
      ratios[key_of(trials[i])].push_back(result.outcome.score_m / truth_result.outcome.score_m);
    } else if (trials[i].roll.group == kGoalGroup) {
      ++out.goal_trials;
      out.reached += result.reached ? 1 : 0;
      out.reached_by_truth += truth_result.reached ? 1 : 0;
    }
  }
  for (const auto& [key, values] : ratios) {
    double sum = 0.0;
    for (const double v : values) sum += v;
    out.speed_ratio.push_back(sum / static_cast<double>(values.size()));
  }
  if (!out.speed_ratio.empty()) {
    out.min_speed_ratio = *std::min_element(out.speed_ratio.begin(), out.speed_ratio.end());
    double sum = 0.0;
    for (const double v : out.speed_ratio) sum += v;
    out.mean_speed_ratio = sum / static_cast<double>(out.speed_ratio.size());
  }
  if (!accuracies.empty()) out.accuracy = pooled(accuracies);
  return out;
}

nlohmann::ordered_json summary_json(const std::string& policy_file,
                                    const std::vector<VariantSummary>& variants) {
  nlohmann::ordered_json json;
  json["policy_file"] = policy_file;
  for (const VariantSummary& v : variants) {
    nlohmann::ordered_json entry{{"trials", v.trials},
                                 {"speed_ratio_per_direction", v.speed_ratio},
                                 {"min_speed_ratio", v.min_speed_ratio},
                                 {"mean_speed_ratio", v.mean_speed_ratio},
                                 {"goal_trials", v.goal_trials},
                                 {"goals_reached", v.reached},
                                 {"goals_reached_by_truth", v.reached_by_truth}};
    if (v.accuracy) {
      const EstimationAccuracy& a = *v.accuracy;
      entry["accuracy"] = {{"samples", a.samples},
                           {"settled_samples", a.settled_samples},
                           {"base_face_right_fraction", a.base_face_right_fraction()},
                           {"orientation_rms_deg", a.orientation_rms_deg},
                           {"orientation_max_deg", a.orientation_max_deg},
                           {"position_rms_m", a.position_rms_m},
                           {"drift_fraction", a.drift_fraction()},
                           {"rolled_m", a.rolled_m}};
    }
    json["variants"][v.variant] = entry;
  }
  return json;
}

std::string plot_script() {
  coordination::experiments::GnuplotScript gp;
  gp.comment("Made by icosa sense trials; rerun with `gnuplot sensing.gp`")
      .png_terminal(1000, 700, {}, false)
      .set("datafile separator ','")
      .set("key outside right")
      .output("paths.png")
      .set_text("title", "estimated (points) and true (lines) paths, 12 directions, first seed")
      .set_text("xlabel", "x [m]")
      .set_text("ylabel", "y [m]")
      .set("size ratio -1")
      .plot({coordination::experiments::PlotSeries::file(
                 "estimates.csv",
                 "using (strcol(1) eq 'estimated' && strcol(2) eq 'directions_far' ? $5 : 1/0):6 "
                 "skip 1 with lines lc rgb 'black'")
                 .titled("truth"),
             coordination::experiments::PlotSeries::same_file(
                 "using (strcol(1) eq 'estimated' && strcol(2) eq 'directions_far' ? $7 : 1/0):8 "
                 "skip 1 with points pt 7 ps 0.3 lc rgb 'red'")
                 .titled("estimate")})
      .set("size noratio")
      .output("orientation.png")
      .set_text("title", "orientation error of the estimate, directions_far, first seed")
      .set_text("xlabel", "time [s]")
      .set_text("ylabel", "error [deg]")
      .plot({coordination::experiments::PlotSeries::file(
                 "estimates.csv",
                 "using (strcol(1) eq 'estimated' && strcol(2) eq 'directions_far' ? $4 : 1/0):9 "
                 "skip 1 with points pt 7 ps 0.2")
                 .titled("estimated (12 directions)")});
  return gp.text();
}

}  // namespace

SensingReport write_sensing_report(const std::filesystem::path& out, const std::string& policy_file,
                                   const std::vector<SensingTrial>& trials,
                                   const std::vector<SensingTrialResult>& results) {
  sim::config::write_file_atomically(out / "sensing_trials.csv", trials_csv(trials, results));
  sim::config::write_file_atomically(out / "estimates.csv", estimates_csv(trials, results));
  SensingReport report;
  const auto truth = truth_by_trial(trials, results);
  std::vector<std::string> names;
  for (const SensingTrial& t : trials) {
    if (std::find(names.begin(), names.end(), t.variant) == names.end()) names.push_back(t.variant);
  }
  for (const std::string& name : names) {
    report.variants.push_back(summarise(name, trials, results, truth));
  }
  sim::config::write_file_atomically(out / "summary.json",
                                     summary_json(policy_file, report.variants).dump(2) + "\n");
  const coordination::experiments::PlotFiles files{out / "estimates.csv", out / "sensing.gp",
                                                   out / "paths.png"};
  if (auto problem = coordination::experiments::draw_plot(files, plot_script());
      problem && !problem->empty()) {
    report.plot_problem = std::move(problem);
  }
  return report;
}

}  // namespace icosa::components::sensing::headless
