// docs/results.md's "How robust these figures are" for the POI mission: its world file with
// half the step (router and coordinator seeds 1 and 2).
#include <gtest/gtest.h>

#include "tests/apps/poi_mission_runs.hpp"

namespace icosa::cli_testing {
namespace {

TEST(ResultsPoiMission, RobustnessToHalfTheStep) {
  const auto runs = expect_variant_rows(
      {{"half step (0.5 ms)", 1, kStep, "step_s: 0.0005\n"},
       {"half step, router and coordinator seed 2", 2, kStep, "step_s: 0.0005\n"}});
  ResultsDoc().expect_states("Halving the step gives " + mean_range(runs) + ", against");
}

}  // namespace
}  // namespace icosa::cli_testing
