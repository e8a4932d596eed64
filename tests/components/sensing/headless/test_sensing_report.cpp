// The sensing trials' report: speed per direction is the variant's mean distance over its
// reference's mean over the same seeds (paired starts), with a standard error; goals are
// counted per seed; each seed moves the start its own way.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "components/sensing/headless/sensing_report.hpp"

namespace icosa::components::sensing::headless {
namespace {

SensingTrial trial(const std::string& variant, std::uint64_t seed, const std::string& group,
                   const std::string& direction) {
  SensingTrial t;
  t.variant = variant;
  t.seed = seed;
  t.roll.group = group;
  t.roll.name = direction;
  return t;
}

SensingTrialResult gained(double metres, bool reached = false) {
  SensingTrialResult r;
  r.roll.result.outcome.score_m = metres;
  r.roll.result.reached = reached;
  return r;
}

struct Trials {
  std::vector<SensingTrial> trials;
  std::vector<SensingTrialResult> results;
  void add(const std::string& variant, std::uint64_t seed, const std::string& direction,
           double metres) {
    trials.push_back(trial(variant, seed, "directions_far", direction));
    results.push_back(gained(metres));
  }
  void add_goal(const std::string& variant, std::uint64_t seed, bool reached) {
    trials.push_back(trial(variant, seed, "directions", "0 deg"));
    results.push_back(gained(20.0, reached));
  }
};

nlohmann::json report_of(const Trials& t, SensingReport* report = nullptr) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("icosa_test_sensing_report_" +
                    std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  std::filesystem::create_directories(dir);
  const SensingReport written = write_sensing_report(dir, "policy.yaml", t.trials, t.results);
  if (report) *report = written;
  std::ifstream in(dir / "summary.json");
  std::stringstream text;
  text << in.rdbuf();
  return nlohmann::json::parse(text.str());
}

TEST(SensingReport, SpeedIsARatioOfMeansOverTheSameSeedsInTheTrialsOrder) {
  Trials t;
  // Two seeds, two directions; "30 deg" before "120 deg" (not the alphabetical order).
  t.add("truth", 1, "30 deg", 30.0);
  t.add("truth", 1, "120 deg", 40.0);
  t.add("truth", 2, "30 deg", 20.0);
  t.add("truth", 2, "120 deg", 40.0);
  t.add("estimated", 1, "30 deg", 27.0);
  t.add("estimated", 1, "120 deg", 44.0);
  t.add("estimated", 2, "30 deg", 23.0);
  t.add("estimated", 2, "120 deg", 36.0);
  const auto json = report_of(t);
  const auto& against = json.at("variants").at("estimated").at("against").at("truth");
  const auto ratios = against.at("speed_ratio_per_direction").get<std::vector<double>>();
  ASSERT_EQ(ratios.size(), 2u);
  EXPECT_DOUBLE_EQ(ratios[0], 25.0 / 25.0);  // 30 deg: mean 25 over mean 25
  EXPECT_DOUBLE_EQ(ratios[1], 40.0 / 40.0);
  EXPECT_DOUBLE_EQ(against.at("min_speed_ratio").get<double>(), 1.0);
  // The truth's spread at 30 deg: sample standard deviation 7.07 over mean 25.
  const auto spread = against.at("reference_spread_per_direction").get<std::vector<double>>();
  EXPECT_NEAR(spread[0], std::sqrt(50.0) / 25.0, 1e-12);
  EXPECT_DOUBLE_EQ(spread[1], 0.0);
  // Standard error at 30 deg: both means' relative errors, first order.
  // Variant: 27, 23 (sample variance 8, of the mean 4); truth: 30, 20 (50, of the mean 25).
  const double relative = 4.0 / (25.0 * 25.0) + 25.0 / (25.0 * 25.0);
  const auto error = against.at("speed_ratio_error_per_direction").get<std::vector<double>>();
  EXPECT_NEAR(error[0], std::sqrt(relative), 1e-12);
}

TEST(SensingReport, EachVariantIsComparedWithEveryReferenceThatRan) {
  Trials t;
  for (std::uint64_t seed : {1u, 2u}) {
    t.add("truth", seed, "0 deg", 40.0);
    t.add("truth_sampled", seed, "0 deg", 20.0);
    t.add("estimated", seed, "0 deg", 30.0);
  }
  SensingReport report;
  const auto json = report_of(t, &report);
  const auto& estimated = json.at("variants").at("estimated").at("against");
  EXPECT_DOUBLE_EQ(estimated.at("truth").at("min_speed_ratio").get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(estimated.at("truth_sampled").at("min_speed_ratio").get<double>(), 1.5);
  // The truth beside the sampled truth, and not beside itself.
  const auto& truth = json.at("variants").at("truth").at("against");
  EXPECT_FALSE(truth.contains("truth"));
  EXPECT_DOUBLE_EQ(truth.at("truth_sampled").at("mean_speed_ratio").get<double>(), 2.0);
  ASSERT_EQ(report.variants.size(), 3u);
  EXPECT_EQ(report.variants[2].speed.size(), 2u);
}

TEST(SensingReport, AnUnjitteredTruthRunsOnceAndIsEverySeedsReference) {
  Trials t;
  t.add("truth", 0, "0 deg", 40.0);
  t.add("estimated", 1, "0 deg", 30.0);
  t.add("estimated", 2, "0 deg", 50.0);
  t.add_goal("truth", 0, true);
  t.add_goal("estimated", 1, true);
  t.add_goal("estimated", 2, false);
  const auto json = report_of(t);
  const auto& estimated = json.at("variants").at("estimated");
  EXPECT_DOUBLE_EQ(estimated.at("against").at("truth").at("min_speed_ratio").get<double>(), 1.0);
  EXPECT_EQ(estimated.at("goals_reached").get<int>(), 1);
  EXPECT_EQ(estimated.at("goal_trials").get<int>(), 2);
  EXPECT_EQ(estimated.at("against").at("truth").at("goals_reached_by_reference").get<int>(), 2);
}

TEST(SensingTrials, EachSeedMovesTheStartItsOwnWayForEveryVariant) {
  EXPECT_EQ(start_jitter(5, 0.0).x, 0.0);
  const auto a = start_jitter(1, 0.001), b = start_jitter(2, 0.001);
  EXPECT_NEAR(std::hypot(a.x, a.y), 0.001, 1e-15);
  EXPECT_GT(std::hypot(a.x - b.x, a.y - b.y), 1e-5);
  coordination::locomotion::flop_roll::FlopRollTrial roll;
  roll.world.robots.resize(1);
  roll.world.robots[0].position_m = {3.0, 4.0, 1.0};
  const auto variants = sensing_variants_named({"truth", "estimated"});
  const auto jittered = sensing_trials(variants, {1, 2}, {roll}, 0.001);
  ASSERT_EQ(jittered.size(), 4u);  // the truth on every seed too
  for (const SensingTrial& t : jittered) {
    const auto offset = start_jitter(t.seed, 0.001);
    EXPECT_DOUBLE_EQ(t.roll.world.robots[0].position_m.x, 3.0 + offset.x) << t.variant;
    EXPECT_DOUBLE_EQ(t.roll.world.robots[0].position_m.y, 4.0 + offset.y) << t.variant;
  }
  const auto nominal = sensing_trials(variants, {1, 2}, {roll}, 0.0);
  ASSERT_EQ(nominal.size(), 3u);  // the truth once, as seed 0
  EXPECT_EQ(nominal[0].seed, 0u);
  EXPECT_EQ(nominal[0].roll.world.robots[0].position_m.x, 3.0);
}

}  // namespace
}  // namespace icosa::components::sensing::headless
