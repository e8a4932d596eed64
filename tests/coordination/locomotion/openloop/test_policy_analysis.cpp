// The analyses of a policy (4.4-4.5): statistics that match their definitions, and batched
// episodes (a muscle disabled, noise draws) that equal the same episode run alone.
#include "coordination/locomotion/openloop/policy_analysis.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "coordination/locomotion/openloop/openloop_experiment.hpp"
#include "coordination/locomotion/openloop/openloop_playback.hpp"
#include "sim/world/world.hpp"
#include "sim/world/world_file.hpp"

namespace icosa::coordination::locomotion::openloop {
namespace {

OpenLoopPolicy test_policy() {
  OpenLoopPolicy policy;
  policy.model = "superball-openloop";
  policy.period_s = 2.0;
  for (std::size_t m = 0; m < 24; ++m) {
    const double a = 0.75 + 0.013 * static_cast<double>(m % 7);
    const double b = 1.05 - 0.011 * static_cast<double>(m % 5);
    policy.signals.push_back(PeriodicSignal{2.0, {a, b, a, 0.9, b}, 0.0});
  }
  return policy;
}

sim::world::WorldSpec one_robot() {
  sim::world::WorldSpec spec;
  spec.robots.push_back(learning_placement(sim::world::load_model_by_name("superball-openloop")));
  return spec;
}

TEST(PolicyAnalysis, ProfilesFollowTheirDefinitions) {
  const OpenLoopPolicy policy = test_policy();
  const PolicyAnalysis a = analyse_policy(one_robot(), policy, 3.0, 0.5);
  ASSERT_EQ(a.muscles.size(), 24u);
  ASSERT_EQ(a.timeline.size(), 7u) << "0, 0.5, ..., 3 s";
  EXPECT_DOUBLE_EQ(a.timeline.back().time_s, 3.0);
  for (std::size_t m = 0; m < 24; ++m) {
    const auto& y = policy.signals[m].preferred_m;
    const MuscleProfile& p = a.muscles[m];
    EXPECT_EQ(p.signal_min_m, *std::min_element(y.begin(), y.end()));
    EXPECT_EQ(p.signal_max_m, *std::max_element(y.begin(), y.end()));
    EXPECT_GT(p.mean_tension_n, 0.0) << m;
    EXPECT_GE(p.max_tension_n, p.mean_tension_n) << m;
    // Rest lengths start at the model's 0.9 m and slew toward the signal's values.
    EXPECT_GE(p.mean_rest_length_m, std::min(p.signal_min_m, 0.9) - 1e-12) << m;
    EXPECT_LE(p.mean_rest_length_m, std::max(p.signal_max_m, 0.9) + 1e-12) << m;
    EXPECT_GE(p.mean_motor_power_w, 0.0);
  }
  for (const TimelineSample& s : a.timeline) EXPECT_GE(s.max_tension_n, s.mean_tension_n);
  // The ground carries the robot all the time: at least one loaded rod end per step.
  EXPECT_GE(a.checks.loaded_contact_steps, 3000);
  EXPECT_LE(a.checks.slipping_contact_steps, a.checks.loaded_contact_steps);
  EXPECT_GE(a.checks.slipping_fraction, 0.0);
  EXPECT_LT(a.checks.deepest_penetration_m, 0.005) << "a stiff floor: millimetres at most";
  EXPECT_GT(a.checks.deepest_penetration_m, 0.0) << "end caps that carry weight press in";
  EXPECT_EQ(a.checks.tension_limit_n, 150.0);
  // The same episode through the plain playback.
  sim::world::World alone(one_robot());
  const auto played =
      play_open_loop(alone, {OpenLoopPlayer(policy.signals, 0.1)}, steps_of(alone, 3.0));
  EXPECT_EQ(a.outcome.distance_m, played[0].distance_m);
}

TEST(PolicyAnalysis, EachDisabledMuscleEpisodeEqualsThatEpisodeAlone) {
  const OpenLoopPolicy policy = test_policy();
  const auto disabled = disabled_muscle_outcomes(one_robot(), policy, 2.0);
  const auto cut = disabled_muscle_outcomes(one_robot(), policy, 2.0, MuscleFailure::cable_cut);
  ASSERT_EQ(disabled.size(), 24u);
  ASSERT_EQ(cut.size(), 24u);
  for (const std::size_t m : {0u, 13u, 23u}) {
    sim::world::World alone(one_robot());
    alone.disable_muscle(0, m);
    const auto played =
        play_open_loop(alone, {OpenLoopPlayer(policy.signals, 0.1)}, steps_of(alone, 2.0));
    EXPECT_EQ(cut[m].distance_m, played[0].distance_m) << m;
    // A stopped motor: that muscle's signal held at the model's starting rest length (0.9 m).
    auto held = policy.signals;
    held[m].preferred_m = {0.9};
    sim::world::World stopped(one_robot());
    const auto played_stopped =
        play_open_loop(stopped, {OpenLoopPlayer(held, 0.1)}, steps_of(stopped, 2.0));
    EXPECT_EQ(disabled[m].distance_m, played_stopped[0].distance_m) << m;
    EXPECT_NE(disabled[m].distance_m, cut[m].distance_m) << m;
  }
  const PolicyAnalysis intact = analyse_policy(one_robot(), policy, 2.0, 1.0);
  std::size_t differ = 0;
  for (const TeamOutcome& o : disabled) differ += o.distance_m != intact.outcome.distance_m;
  EXPECT_GT(differ, 20u) << "disabling a muscle changes the motion";
}

TEST(PolicyAnalysis, RobustnessRunsTheConditionsItNames) {
  const OpenLoopPolicy policy = test_policy();
  const auto conditions = standard_conditions(3);
  ASSERT_EQ(conditions.size(), 6u);
  const auto results = robustness(one_robot(), policy, 2.0, conditions);
  ASSERT_EQ(results.size(), 6u);
  const PolicyAnalysis intact = analyse_policy(one_robot(), policy, 2.0, 1.0);
  EXPECT_EQ(results[0].condition.name, "flat");
  EXPECT_EQ(results[0].mean_m, intact.outcome.score_m);
  for (const std::size_t noisy : {1u, 2u}) {
    ASSERT_EQ(results[noisy].runs.size(), 3u);
    EXPECT_NE(results[noisy].runs[0].distance_m, results[noisy].runs[1].distance_m)
        << "each run draws its own noise";
    EXPECT_LE(results[noisy].min_m, results[noisy].mean_m);
    EXPECT_GE(results[noisy].max_m, results[noisy].mean_m);
  }
  for (const std::size_t incline : {3u, 4u}) {
    EXPECT_GT(results[incline].flat_same_turn_m, 0.0);
    EXPECT_NE(results[incline].mean_m, results[incline].flat_same_turn_m) << "the slope matters";
  }
  EXPECT_EQ(results[5].condition.step_s, 0.0005);
  EXPECT_NE(results[5].mean_m, results[0].mean_m) << "another step, another rounding";
  EXPECT_NEAR(results[5].mean_m, results[0].mean_m, 0.5 * results[0].mean_m + 0.05)
      << "but about the same motion over 2 s";
}

}  // namespace
}  // namespace icosa::coordination::locomotion::openloop
