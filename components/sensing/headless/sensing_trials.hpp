#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "components/sensing/headless/estimation_accuracy.hpp"
#include "components/sensing/headless/sensing_variants.hpp"
#include "coordination/locomotion/flop_roll/flop_roll_trials.hpp"

// Flop and roll on what a real robot can know, headless: the chapter 5 direction trials with
// the controller reading a state estimator fed by the sensor models, beside the same trials
// on the truth (docs/results.md, "Sensing"; `icosa sense trials`).
namespace icosa::components::sensing::headless {

struct SensingTrial {
  std::string variant;
  std::uint64_t seed = 0;  // of the sensors' noise (the truth has none: seed 0)
  coordination::locomotion::flop_roll::FlopRollTrial roll;
};

struct SensingTrialResult {
  coordination::locomotion::flop_roll::FlopRollTrialResult roll;
  std::optional<EstimationAccuracy> accuracy;  // estimated variants
  std::vector<AccuracySample> samples;         // estimated variants: every 0.1 s
};

// Every (variant, seed, trial of `roll_trials`); the truth variant once (it has no noise).
std::vector<SensingTrial> sensing_trials(
    const std::vector<SensingVariant>& variants, const std::vector<std::uint64_t>& seeds,
    const std::vector<coordination::locomotion::flop_roll::FlopRollTrial>& roll_trials);

// Plays them (`threads` at a time, 0: all cores); results in the trials' order.
std::vector<SensingTrialResult> run_sensing_trials(
    const coordination::locomotion::flop_roll::FlopRollPolicy& policy,
    const std::vector<SensingTrial>& trials, unsigned threads,
    const std::function<void(std::size_t done, std::size_t total)>& progress = {});

}  // namespace icosa::components::sensing::headless
