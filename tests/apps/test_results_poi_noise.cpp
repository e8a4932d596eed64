// docs/results.md's "How robust these figures are" for the POI mission: its world file with
// 10 % actuation noise (world seeds 2 and 3).
#include <gtest/gtest.h>

#include "tests/apps/poi_mission_runs.hpp"

namespace icosa::cli_testing {
namespace {

TEST(ResultsPoiMission, RobustnessToActuationNoise) {
  const auto runs = expect_variant_rows({{"10 % actuation noise, world seed 2", 1, kStep,
                                          kStep + "seed: 2\nactuation_noise_percent: 10\n"},
                                         {"10 % actuation noise, world seed 3", 1, kStep,
                                          kStep + "seed: 3\nactuation_noise_percent: 10\n"}});
  ResultsDoc().expect_states("With noise the figure lands at " + mean_range(runs) + ", against");
}

}  // namespace
}  // namespace icosa::cli_testing
