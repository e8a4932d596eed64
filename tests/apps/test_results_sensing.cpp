// docs/results.md's "Sensing" figures for the shipped flop-and-roll policy, pinned on their
// fast variant: `icosa sense trials` toward 100 m goals in 12 directions for 60 s, seed 1 (its
// noise and its start 1 mm aside), the controller on the truth, on the truth as late as the
// sensors, and on the state estimator fed by the default sensor models.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/apps/cli_test_support.hpp"
#include "tests/apps/results_doc.hpp"

namespace icosa::cli_testing {
namespace {

std::string speed_cells(const nlohmann::json& against) {
  return fixed(against.at("min_speed_ratio").get<double>(), 2) + " | " +
         fixed(against.at("mean_speed_ratio").get<double>(), 2);
}

// "| estimated | 0.71 | 1.02 | 0.86 | 0.98 | 99.2 % | 1.09 deg | 6.5 % |" from summary.json's
// variant: speed min and mean against the truth, then against the sampled truth, accuracy.
std::string sensing_row(const std::string& variant, const nlohmann::json& summary) {
  const auto& v = summary.at("variants").at(variant);
  const auto& a = v.at("accuracy");
  return "| " + variant + " | " + speed_cells(v.at("against").at("truth")) + " | " +
         speed_cells(v.at("against").at("truth_sampled")) + " | " +
         fixed(100.0 * a.at("base_face_right_fraction").get<double>(), 1) + " % | " +
         fixed(a.at("orientation_rms_deg").get<double>(), 2) + " deg | " +
         fixed(100.0 * a.at("drift_fraction").get<double>(), 1) + " % |";
}

TEST(ResultsSensing, FlopAndRollOnTheEstimateSeedOne) {
  TemporaryDirectory dir;
  const auto run = run_icosa(
      {"sense", "trials", source("config/policies/flop_roll.yaml"), "--group", "directions_far",
       "--variant", "truth", "--variant", "truth_sampled", "--variant", "estimated", "--variant",
       "no_switches", "--seeds", "1", "--out", dir.path().string()},
      {}, std::chrono::minutes(10));
  ASSERT_EQ(run.exit_code, 0) << describe(run);
  const auto summary =
      nlohmann::json::parse(icosa::testing::read_text(dir.path() / "summary.json"));
  const ResultsDoc doc;
  doc.expect_states(sensing_row("estimated", summary));
  doc.expect_states(sensing_row("no_switches", summary));
}

}  // namespace
}  // namespace icosa::cli_testing
