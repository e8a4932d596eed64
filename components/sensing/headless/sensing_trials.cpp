#include "components/sensing/headless/sensing_trials.hpp"

#include <cmath>
#include <memory>
#include <numbers>

#include "components/sensing/headless/estimated_senses.hpp"
#include "components/sensing/headless/sampled_truth_senses.hpp"
#include "sim/config/seed_mix.hpp"
#include "sim/sensors/noise_stream.hpp"

namespace icosa::components::sensing::headless {

namespace flop_roll = coordination::locomotion::flop_roll;

sim::geometry::Vec3 start_jitter(std::uint64_t seed, double jitter_m) {
  if (jitter_m == 0.0) return {0.0, 0.0, 0.0};
  const double turn = static_cast<double>(sim::config::splitmix64(seed) >> 11) * 0x1.0p-53;
  const double angle = 2.0 * std::numbers::pi * turn;
  return {jitter_m * std::cos(angle), jitter_m * std::sin(angle), 0.0};
}

std::vector<SensingTrial> sensing_trials(const std::vector<SensingVariant>& variants,
                                         const std::vector<std::uint64_t>& seeds,
                                         const std::vector<flop_roll::FlopRollTrial>& roll_trials,
                                         double start_jitter_m) {
  std::vector<SensingTrial> out;
  for (const SensingVariant& variant : variants) {
    const bool once = variant.truth && start_jitter_m == 0.0;
    const std::vector<std::uint64_t> draws = once ? std::vector<std::uint64_t>{0} : seeds;
    for (const std::uint64_t seed : draws) {
      const sim::geometry::Vec3 offset = start_jitter(seed, start_jitter_m);
      for (const flop_roll::FlopRollTrial& roll : roll_trials) {
        SensingTrial trial{variant.name, seed, roll};
        for (auto& robot : trial.roll.world.robots) {
          robot.position_m.x += offset.x;
          robot.position_m.y += offset.y;
        }
        if (variant.sampled_truth) {
          trial.roll.senses = [variant](const sim::world::World& world) {
            return std::make_shared<SampledTruthSenses>(world, variant.measured.rate_hz,
                                                        variant.measured.latency_s);
          };
        } else if (!variant.truth) {
          trial.roll.senses = [variant, seed](const sim::world::World& world) {
            sim::sensors::SensorSpec measured = variant.measured;
            measured.seed = seed;
            return std::make_shared<EstimatedSenses>(world, measured, variant.expected,
                                                     sim::sensors::robot_sensor_seed(seed, 0),
                                                     variant.use_contact_switches);
          };
        }
        out.push_back(std::move(trial));
      }
    }
  }
  return out;
}

std::vector<SensingTrialResult> run_sensing_trials(
    const flop_roll::FlopRollPolicy& policy, const std::vector<SensingTrial>& trials,
    unsigned threads, const std::function<void(std::size_t, std::size_t)>& progress) {
  std::vector<flop_roll::FlopRollTrial> rolls;
  for (const SensingTrial& t : trials) rolls.push_back(t.roll);
  std::vector<flop_roll::FlopRollTrialResult> played =
      flop_roll::run_trials(policy, rolls, threads, 0.25, progress);
  std::vector<SensingTrialResult> out;
  for (flop_roll::FlopRollTrialResult& roll : played) {
    SensingTrialResult result;
    if (const auto* senses = dynamic_cast<const EstimatedSenses*>(roll.senses.get())) {
      result.accuracy = senses->accuracy();
      result.samples = senses->samples();
    }
    roll.senses.reset();  // the estimator and sensors are large; keep what was measured
    result.roll = std::move(roll);
    out.push_back(std::move(result));
  }
  return out;
}

}  // namespace icosa::components::sensing::headless
