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
  // Of the sensors' noise and of the start's jitter (the truth without jitter: seed 0).
  std::uint64_t seed = 0;
  coordination::locomotion::flop_roll::FlopRollTrial roll;
};

// Flop and roll is chaotic: a start 0.1 mm higher changes the distance gained in 60 s by up to
// a quarter. One truth run per direction is then no reference for a 10 % comparison, so each
// seed also moves the start this far sideways, in a direction of its own, for every variant
// and the truth alike: the speed per direction is a mean over seeds on both sides, paired.
inline constexpr double kDefaultStartJitterM = 0.001;

// The sideways offset of seed `seed`'s start, `jitter_m` long (zero when `jitter_m` is).
sim::geometry::Vec3 start_jitter(std::uint64_t seed, double jitter_m);

struct SensingTrialResult {
  coordination::locomotion::flop_roll::FlopRollTrialResult roll;
  std::optional<EstimationAccuracy> accuracy;  // estimated variants
  std::vector<AccuracySample> samples;         // estimated variants: every 0.1 s
};

// Every (variant, seed, trial of `roll_trials`), each seed's start moved by start_jitter; with
// no jitter the truth runs once (it has no noise), as seed 0.
std::vector<SensingTrial> sensing_trials(
    const std::vector<SensingVariant>& variants, const std::vector<std::uint64_t>& seeds,
    const std::vector<coordination::locomotion::flop_roll::FlopRollTrial>& roll_trials,
    double start_jitter_m = kDefaultStartJitterM);

// Plays them (`threads` at a time, 0: all cores); results in the trials' order.
std::vector<SensingTrialResult> run_sensing_trials(
    const coordination::locomotion::flop_roll::FlopRollPolicy& policy,
    const std::vector<SensingTrial>& trials, unsigned threads,
    const std::function<void(std::size_t done, std::size_t total)>& progress = {});

}  // namespace icosa::components::sensing::headless
