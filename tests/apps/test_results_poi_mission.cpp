// docs/results.md's figures for the shipped POI mission (config/missions/poi_mission.yaml, and
// its abstraction poi_mission_abstract.yaml), measured as scripts/reproduce-missions.sh does:
// each mission run to its end with the coordinator's and the router's seeds set to 1, 2, 3.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/apps/cli_test_support.hpp"
#include "tests/apps/csv_table.hpp"
#include "tests/apps/results_doc.hpp"

namespace icosa::cli_testing {
namespace {

using icosa::testing::CommandResult;
using icosa::testing::read_text;

struct MissionFigures {
  int at_end = 0, ever = 0;
  double mean_observed = 0.0;  // over the timeline's samples
  std::size_t fewest_assignments = 0, most_assignments = 0;
  int replans = 0;
};

// The shipped mission `name` with its seeds set to `seed`, run to its end in `dir`.
MissionFigures run_mission(const std::string& name, int seed, const std::filesystem::path& dir) {
  const auto summary = dir / "summary.json";
  std::vector<std::pair<std::string, std::string>> edits{
      {"      decision_period_s: 10\n",
       "      decision_period_s: 10\n      seed: " + std::to_string(seed) + "\n"}};
  if (name == "poi_mission") {
    edits.push_back({"      planner: rrt_connect\n      seed: 1\n",
                     "      planner: rrt_connect\n      seed: " + std::to_string(seed) + "\n"});
    edits.push_back({"summary_file: runs/poi_mission/router.json",
                     "summary_file: " + (dir / "router.json").string()});
  }
  const std::string mission = shipped_mission(name, dir, summary, edits);
  const CommandResult run =
      run_icosa({"run", mission, "--duration", "900"}, {}, std::chrono::minutes(15));
  EXPECT_EQ(run.exit_code, 0) << describe(run);
  const auto json = nlohmann::json::parse(read_text(summary));
  MissionFigures f;
  f.at_end = json["pois_observed_at_end"];
  f.ever = json["pois_ever_observed"];
  f.replans = json.value("replans", 0);
  const CsvTable timeline(read_text(dir / "summary_timeline.csv"));
  for (const auto& row : timeline.rows()) {
    f.mean_observed += row.number("pois_observed") / static_cast<double>(timeline.rows().size());
  }
  f.fewest_assignments = 1000;
  for (const auto& robot : json["robots"]) {
    f.fewest_assignments = std::min(f.fewest_assignments, robot["assignments"].size());
    f.most_assignments = std::max(f.most_assignments, robot["assignments"].size());
  }
  return f;
}

// The doc's row of a mission over seeds 1-3: "| label | 3 / 2 / 2 | 5 / 4 / 3 | 1.50 / 1.67 /
// 1.74 (mean 1.64) | 2-5 | 23 / 20 / 24 |" (the last cell "0" without replans).
std::string table_row(const std::string& label, const std::vector<MissionFigures>& runs,
                      bool with_replans) {
  std::string at_end, ever, mean, replans;
  double mean_of_means = 0.0;
  std::size_t fewest = 1000, most = 0;
  for (const auto& f : runs) {
    const auto join = [](std::string& cell, const std::string& value) {
      cell += (cell.empty() ? "" : " / ") + value;
    };
    join(at_end, std::to_string(f.at_end));
    join(ever, std::to_string(f.ever));
    join(mean, fixed(f.mean_observed, 2));
    join(replans, std::to_string(f.replans));
    mean_of_means += f.mean_observed / static_cast<double>(runs.size());
    fewest = std::min(fewest, f.fewest_assignments);
    most = std::max(most, f.most_assignments);
  }
  return "| " + label + " | " + at_end + " | " + ever + " | " + mean + " (mean " +
         fixed(mean_of_means, 2) + ") | " + std::to_string(fewest) + "-" + std::to_string(most) +
         " | " + (with_replans ? replans : "0") + " |";
}

TEST(ResultsPoiMission, SimbodyOverThreeSeeds) {
  TemporaryDirectory dir;
  std::vector<MissionFigures> runs;
  for (const int seed : {1, 2, 3}) {
    const auto seed_dir = dir.path() / ("seed" + std::to_string(seed));
    std::filesystem::create_directories(seed_dir);
    runs.push_back(run_mission("poi_mission", seed, seed_dir));
  }
  const ResultsDoc doc;
  doc.expect_states(table_row("Simbody, calibrated, seeds 1 / 2 / 3", runs, true));
  doc.expect_states("| shipped (step 1 ms, no noise) | " + std::to_string(runs[0].at_end) + " | " +
                    std::to_string(runs[0].ever) + " | " + fixed(runs[0].mean_observed, 2) + " | " +
                    std::to_string(runs[0].replans) + " |");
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
      const auto seed_dir = dir.path() / ("seed" + std::to_string(seed));
      std::filesystem::create_directories(seed_dir);
      runs.push_back(run_mission("poi_mission_abstract", seed, seed_dir));
    }
    row = table_row(label, runs, false);
  }
  doc.expect_states(row);
}

}  // namespace
}  // namespace icosa::cli_testing
