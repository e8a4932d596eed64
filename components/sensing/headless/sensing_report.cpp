#include "components/sensing/headless/sensing_report.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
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

// A reference variant's result of each trial, by group, name and seed.
using SeededKey = std::pair<TrialKey, std::uint64_t>;
using ReferenceRuns = std::map<SeededKey, const SensingTrialResult*>;

ReferenceRuns runs_of(const std::string& reference, const std::vector<SensingTrial>& trials,
                      const std::vector<SensingTrialResult>& results) {
  ReferenceRuns out;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    if (trials[i].variant == reference) out[{key_of(trials[i]), trials[i].seed}] = &results[i];
  }
  return out;
}

// The reference's run paired with a trial: same direction and seed (start), else its only run.
const SensingTrialResult* paired_run(const ReferenceRuns& runs, const SensingTrial& trial) {
  for (const std::uint64_t seed : {trial.seed, std::uint64_t{0}}) {
    if (const auto found = runs.find({key_of(trial), seed}); found != runs.end()) {
      return found->second;
    }
  }
  return nullptr;
}

struct MeanAndSpread {
  double mean = 0.0, variance_of_mean = 0.0;  // the sample mean and its variance
};

MeanAndSpread mean_and_spread(const std::vector<double>& values) {
  MeanAndSpread out;
  const double n = static_cast<double>(values.size());
  for (const double v : values) out.mean += v / n;
  if (values.size() < 2) return out;
  double squares = 0.0;
  for (const double v : values) squares += (v - out.mean) * (v - out.mean);
  out.variance_of_mean = squares / (n - 1.0) / n;
  return out;
}

// Distances gained, the variant's and its reference's, per direction (in the trials' order).
using PairedDistances = std::vector<std::pair<std::vector<double>, std::vector<double>>>;

// Per direction: the variant's mean distance over the reference's, over the same seeds, and
// the ratio's standard error (first order, both means' sampling errors).
void summarise_speed(const PairedDistances& distances, SpeedComparison& out) {
  for (const auto& [variant_m, reference_m] : distances) {
    const MeanAndSpread variant = mean_and_spread(variant_m);
    const MeanAndSpread reference = mean_and_spread(reference_m);
    const double ratio = variant.mean / reference.mean;
    const double relative =
        (variant.mean > 0.0 ? variant.variance_of_mean / (variant.mean * variant.mean) : 0.0) +
        reference.variance_of_mean / (reference.mean * reference.mean);
    out.ratio.push_back(ratio);
    out.error.push_back(ratio * std::sqrt(relative));
    out.reference_spread.push_back(
        std::sqrt(reference.variance_of_mean * static_cast<double>(reference_m.size())) /
        reference.mean);
  }
  if (out.ratio.empty()) return;
  out.min = *std::min_element(out.ratio.begin(), out.ratio.end());
  out.mean = mean_and_spread(out.ratio).mean;
}

SpeedComparison compare(const std::string& variant, const std::string& reference,
                        const std::vector<SensingTrial>& trials,
                        const std::vector<SensingTrialResult>& results) {
  SpeedComparison out;
  out.reference = reference;
  const ReferenceRuns runs = runs_of(reference, trials, results);
  std::vector<TrialKey> order;
  PairedDistances distances;
  std::vector<double> values;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    if (trials[i].variant != variant) continue;
    const SensingTrialResult* paired = paired_run(runs, trials[i]);
    if (!paired) continue;
    const auto& mine = results[i].roll.result;
    const auto& theirs = paired->roll.result;
    if (trials[i].roll.group == kGoalGroup) out.reached_by_reference += theirs.reached ? 1 : 0;
    if (trials[i].roll.group != kSpeedGroup || theirs.outcome.score_m <= 0.0) continue;
    const auto index = static_cast<std::size_t>(
        std::find(order.begin(), order.end(), key_of(trials[i])) - order.begin());
    if (index == order.size()) {
      order.push_back(key_of(trials[i]));
      distances.emplace_back();
      values.push_back(trials[i].roll.value);
    }
    auto& pair = distances[index];
    pair.first.push_back(mine.outcome.score_m);
    pair.second.push_back(theirs.outcome.score_m);
  }
  summarise_speed(distances, out);
  out.direction_deg = values;
  return out;
}

VariantSummary summarise(const std::string& variant, const std::vector<SensingTrial>& trials,
                         const std::vector<SensingTrialResult>& results,
                         const std::vector<std::string>& references) {
  VariantSummary out;
  out.variant = variant;
  std::vector<EstimationAccuracy> accuracies;
  for (std::size_t i = 0; i < trials.size(); ++i) {
    if (trials[i].variant != variant) continue;
    ++out.trials;
    if (results[i].accuracy) accuracies.push_back(*results[i].accuracy);
    if (trials[i].roll.group != kGoalGroup) continue;
    ++out.goal_trials;
    out.reached += results[i].roll.result.reached ? 1 : 0;
  }
  for (const std::string& reference : references) {
    if (reference != variant) out.speed.push_back(compare(variant, reference, trials, results));
  }
  if (!accuracies.empty()) out.accuracy = pooled(accuracies);
  return out;
}

nlohmann::ordered_json summary_json(const std::string& policy_file,
                                    const std::vector<VariantSummary>& variants) {
  nlohmann::ordered_json json;
  json["policy_file"] = policy_file;
  for (const VariantSummary& v : variants) {
    nlohmann::ordered_json entry{
        {"trials", v.trials}, {"goal_trials", v.goal_trials}, {"goals_reached", v.reached}};
    for (const SpeedComparison& c : v.speed) {
      entry["against"][c.reference] = {{"speed_ratio_per_direction", c.ratio},
                                       {"speed_ratio_error_per_direction", c.error},
                                       {"reference_spread_per_direction", c.reference_spread},
                                       {"min_speed_ratio", c.min},
                                       {"mean_speed_ratio", c.mean},
                                       {"goals_reached_by_reference", c.reached_by_reference}};
    }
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

std::string speed_csv(const std::vector<VariantSummary>& variants) {
  std::string csv = "variant,reference,direction_deg,speed_ratio,standard_error,reference_spread\n";
  for (const VariantSummary& v : variants) {
    for (const SpeedComparison& c : v.speed) {
      for (std::size_t d = 0; d < c.ratio.size(); ++d) {
        csv += fmt::format("{},{},{},{:.4f},{:.4f},{:.4f}\n", v.variant, c.reference,
                           c.direction_deg[d], c.ratio[d], c.error[d], c.reference_spread[d]);
      }
    }
  }
  return csv;
}

// speed.png: per direction, the estimate over the truth and over the sampled truth, and the
// sampled truth over the truth (what the sensors' timing alone does).
void plot_speed(coordination::experiments::GnuplotScript& gp) {
  namespace ex = coordination::experiments;
  const auto series = [](const std::string& variant, const std::string& reference) {
    return "using (strcol(1) eq '" + variant + "' && strcol(2) eq '" + reference +
           "' ? $3 : 1/0):4:5 skip 1 with yerrorlines";
  };
  gp.output("speed.png")
      .set_text("title", "distance gained over the reference's, mean over the seeds (+- s.e.)")
      .set_text("xlabel", "goal direction [deg]")
      .set_text("ylabel", "speed ratio")
      .set("xrange [-15:345]")
      .set("xtics 30")
      .plot(
          {ex::PlotSeries::file("speed.csv", series("estimated", "truth"))
               .titled("estimated / truth"),
           ex::PlotSeries::same_file(series("estimated", "truth_sampled"))
               .titled("estimated / truth sampled"),
           ex::PlotSeries::same_file(series("truth_sampled", "truth"))
               .titled("truth sampled / truth"),
           ex::PlotSeries::same_file(series("no_switches", "truth")).titled("no switches / truth"),
           ex::PlotSeries::expression("0.9", "with lines dt 2 lc rgb 'gray'").titled("0.9")});
  gp.unset("xrange").set("xtics autofreq");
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
  plot_speed(gp);
  return gp.text();
}

}  // namespace

SensingReport write_sensing_report(const std::filesystem::path& out, const std::string& policy_file,
                                   const std::vector<SensingTrial>& trials,
                                   const std::vector<SensingTrialResult>& results) {
  sim::config::write_file_atomically(out / "sensing_trials.csv", trials_csv(trials, results));
  sim::config::write_file_atomically(out / "estimates.csv", estimates_csv(trials, results));
  SensingReport report;
  std::vector<std::string> names;
  for (const SensingTrial& t : trials) {
    if (std::find(names.begin(), names.end(), t.variant) == names.end()) names.push_back(t.variant);
  }
  std::vector<std::string> references;
  for (const char* reference : {"truth", "truth_sampled"}) {
    if (std::find(names.begin(), names.end(), reference) != names.end()) {
      references.push_back(reference);
    }
  }
  for (const std::string& name : names) {
    report.variants.push_back(summarise(name, trials, results, references));
  }
  sim::config::write_file_atomically(out / "summary.json",
                                     summary_json(policy_file, report.variants).dump(2) + "\n");
  sim::config::write_file_atomically(out / "speed.csv", speed_csv(report.variants));
  const coordination::experiments::PlotFiles files{out / "estimates.csv", out / "sensing.gp",
                                                   out / "paths.png"};
  if (auto problem = coordination::experiments::draw_plot(files, plot_script());
      problem && !problem->empty()) {
    report.plot_problem = std::move(problem);
  }
  return report;
}

}  // namespace icosa::components::sensing::headless
