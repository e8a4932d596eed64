// docs/results.md's figures for the shipped POI mission (config/missions/poi_mission.yaml, and
// its abstraction poi_mission_abstract.yaml), measured as scripts/reproduce-missions.sh does:
// each mission run to its end with the coordinator's and the router's seeds set to 1, 2, 3.
#include <gtest/gtest.h>

#include "tests/apps/poi_mission_runs.hpp"

namespace icosa::cli_testing {
namespace {

// The shipped mission on `state` (empty: its file's, estimated).
std::vector<MissionFigures> simbody_runs(const std::string& state) {
  TemporaryDirectory dir;
  std::vector<MissionFigures> runs;
  for (const int seed : {1, 2, 3}) {
    runs.push_back(
        run_mission("poi_mission", seed, dir.path() / ("seed" + std::to_string(seed)), "", state));
  }
  return runs;
}

// The shipped mission: its controllers on the state estimators' estimates.
TEST(ResultsPoiMission, SimbodyOnEstimatesOverThreeSeeds) {
  const ResultsDoc doc;
  doc.expect_states(
      table_row("Simbody, estimated state (shipped), seeds 1 / 2 / 3", simbody_runs(""), true));
}

// The same on the truth (what the robustness table varies).
TEST(ResultsPoiMission, SimbodyOverThreeSeeds) {
  const std::vector<MissionFigures> runs = simbody_runs("ground_truth");
  const ResultsDoc doc;
  doc.expect_states(table_row("Simbody, ground-truth state, seeds 1 / 2 / 3", runs, true));
  doc.expect_states(variant_row("shipped (step 1 ms, no noise)", runs[0]));
  doc.expect_states("against " + mean_range(runs) + " for the three seeds at the shipped step");
  doc.expect_states("against " + fixed(runs[0].mean_observed, 2) + " and " +
                    fixed(runs[1].mean_observed, 2) + " for seeds 1 and 2 at the shipped step");
}

// The abstraction's world runs free, not in lockstep with the coordinator (the Simbody world
// waits for it): on a loaded machine a decision can see robots a sample later and its figures
// move. The doc states what an unloaded run gives; up to three tries.
TEST(ResultsPoiMission, TheAbstractionOverThreeSeeds) {
  const ResultsDoc doc;
  const std::string label = "abstraction, calibrated, seeds 1 / 2 / 3";
  std::string row;
  for (int attempt = 0; attempt < 3 && (row.empty() || !doc.states(row)); ++attempt) {
    TemporaryDirectory dir;
    std::vector<MissionFigures> runs;
    for (const int seed : {1, 2, 3}) {
      runs.push_back(
          run_mission("poi_mission_abstract", seed, dir.path() / ("seed" + std::to_string(seed))));
    }
    row = table_row(label, runs, false);
  }
  doc.expect_states(row);
}

}  // namespace
}  // namespace icosa::cli_testing
