#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "components/sensing/headless/sensing_trials.hpp"

namespace icosa::components::sensing::headless {

// One variant's figures beside the truth, paired by trial (same group and direction).
struct VariantSummary {
  std::string variant;
  std::size_t trials = 0;
  // Distance gained toward the goal over the truth's, mean over seeds, per trial of the
  // speed group (directions_far); its minimum over directions and its mean.
  std::vector<double> speed_ratio;
  double min_speed_ratio = 0.0, mean_speed_ratio = 0.0;
  // Goals of the goal group (directions) reached: by this variant (each seed counted) and by
  // the truth in the same trials.
  std::size_t reached = 0, reached_by_truth = 0, goal_trials = 0;
  std::optional<EstimationAccuracy> accuracy;  // pooled over its trials (not for the truth)
};

struct SensingReport {
  std::vector<VariantSummary> variants;
  std::optional<std::string> plot_problem;  // gnuplot's complaint, when it could not draw
};

// Writes <out>/sensing_trials.csv (a row per trial), estimates.csv (estimate beside truth
// every 0.1 s, first seed), summary.json and sensing.gp (speed.png, paths.png,
// orientation.png with gnuplot); returns the summaries.
SensingReport write_sensing_report(const std::filesystem::path& out, const std::string& policy_file,
                                   const std::vector<SensingTrial>& trials,
                                   const std::vector<SensingTrialResult>& results);

}  // namespace icosa::components::sensing::headless
