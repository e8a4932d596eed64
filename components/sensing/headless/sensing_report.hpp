#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "components/sensing/headless/sensing_trials.hpp"

namespace icosa::components::sensing::headless {

// A variant's speed beside a reference variant's (the truth, or the truth as late as the
// sensors), paired by trial: same group, direction and seed (the start), or the reference's
// only run when starts are not jittered.
struct SpeedComparison {
  std::string reference;
  // Per trial of the speed group (directions_far), in the trials' order: the variant's mean
  // distance gained toward the goal over the reference's mean in the same direction and
  // seeds, that ratio's standard error, and the reference's own spread over the seeds
  // (standard deviation over mean: the gait's chaos); the ratio's minimum and its mean.
  std::vector<double> ratio, error, reference_spread;
  std::vector<double> direction_deg;  // each ratio's trial value (its goal's direction)
  double min = 0.0, mean = 0.0;
  std::size_t reached_by_reference = 0;  // goals of the goal group, in the same trials
};

struct VariantSummary {
  std::string variant;
  std::size_t trials = 0;
  // Goals of the goal group (directions) reached, each seed counted.
  std::size_t reached = 0, goal_trials = 0;
  std::vector<SpeedComparison> speed;          // against each reference that ran
  std::optional<EstimationAccuracy> accuracy;  // pooled over its trials (estimated variants)
};

struct SensingReport {
  std::vector<VariantSummary> variants;
  std::optional<std::string> plot_problem;  // gnuplot's complaint, when it could not draw
};

// Writes <out>/sensing_trials.csv (a row per trial), estimates.csv (estimate beside truth
// every 0.1 s, first seed), speed.csv (a row per variant, reference and direction),
// summary.json and sensing.gp (speed.png, paths.png, orientation.png with gnuplot); returns
// the summaries.
SensingReport write_sensing_report(const std::filesystem::path& out, const std::string& policy_file,
                                   const std::vector<SensingTrial>& trials,
                                   const std::vector<SensingTrialResult>& results);

}  // namespace icosa::components::sensing::headless
