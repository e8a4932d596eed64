// docs/results.md's figures for the shipped POI mission (config/missions/poi_mission.yaml, and
// its abstraction poi_mission_abstract.yaml), measured as scripts/reproduce-missions.sh does:
// each mission run to its end with the coordinator's and the router's seeds set to 1, 2, 3;
// and the Simbody mission's robustness table (its world file with actuation noise, half the
// step).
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

// The shipped mission `name` with its seeds set to `seed` (and its world file `world` instead
// of config/worlds/poi_field.yaml, when given), run to its end in `dir` (made here).
MissionFigures run_mission(const std::string& name, int seed, const std::filesystem::path& dir,
                           const std::string& world = "") {
  std::filesystem::create_directories(dir);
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
  if (!world.empty()) {
    // Each edit replaces the first use left: the world's, the router's, the scorer's.
    for (int component = 0; component < 3; ++component) {
      edits.push_back(
          {"world_file: " + source("config/worlds/poi_field.yaml"), "world_file: " + world});
    }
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

// The doc's row of one run in "How robust these figures are": "| label | 2 | 3 | 1.77 | 28 |".
std::string variant_row(const std::string& label, const MissionFigures& f) {
  return "| " + label + " | " + std::to_string(f.at_end) + " | " + std::to_string(f.ever) + " | " +
         fixed(f.mean_observed, 2) + " | " + std::to_string(f.replans) + " |";
}

// "2.29-3.36": the lowest and the highest mean observed over time of `runs`.
std::string mean_range(const std::vector<MissionFigures>& runs) {
  const auto [low, high] = std::minmax_element(
      runs.begin(), runs.end(),
      [](const auto& a, const auto& b) { return a.mean_observed < b.mean_observed; });
  return fixed(low->mean_observed, 2) + "-" + fixed(high->mean_observed, 2);
}

TEST(ResultsPoiMission, SimbodyOverThreeSeeds) {
  TemporaryDirectory dir;
  std::vector<MissionFigures> runs;
  for (const int seed : {1, 2, 3}) {
    runs.push_back(run_mission("poi_mission", seed, dir.path() / ("seed" + std::to_string(seed))));
  }
  const ResultsDoc doc;
  doc.expect_states(table_row("Simbody, calibrated, seeds 1 / 2 / 3", runs, true));
  doc.expect_states(variant_row("shipped (step 1 ms, no noise)", runs[0]));
  doc.expect_states("against " + mean_range(runs) + " for the three seeds at the shipped step");
  doc.expect_states("against " + fixed(runs[0].mean_observed, 2) + " and " +
                    fixed(runs[1].mean_observed, 2) + " for seeds 1 and 2 at the shipped step");
}

// "How robust these figures are": the Simbody mission, its world file
// (config/worlds/poi_field.yaml) with `from` replaced by `to`, and seeds `seed` (the
// coordinator's and the router's).
struct Variant {
  std::string label;
  int seed = 1;
  std::string from, to;
};

// Each variant run to its end: its row of the table. The figures of all of them, in order.
std::vector<MissionFigures> expect_variant_rows(const std::vector<Variant>& variants) {
  TemporaryDirectory dir;
  const ResultsDoc doc;
  const std::string field = read_text(source("config/worlds/poi_field.yaml"));
  std::vector<MissionFigures> runs;
  for (std::size_t v = 0; v < variants.size(); ++v) {
    const auto variant_dir = dir.path() / ("variant" + std::to_string(v));
    std::filesystem::create_directories(variant_dir);  // for its world file
    std::string world = field;
    const auto at = world.find(variants[v].from);
    EXPECT_NE(at, std::string::npos) << variants[v].from;
    if (at != std::string::npos) world.replace(at, variants[v].from.size(), variants[v].to);
    runs.push_back(run_mission("poi_mission", variants[v].seed, variant_dir,
                               write_file(variant_dir / "poi_field.yaml", world)));
    doc.expect_states(variant_row(variants[v].label, runs.back()));
  }
  return runs;
}

const std::string kStep = "step_s: 0.001\n";

TEST(ResultsPoiMission, RobustnessToActuationNoise) {
  const auto runs = expect_variant_rows({{"10 % actuation noise, world seed 2", 1, kStep,
                                          kStep + "seed: 2\nactuation_noise_percent: 10\n"},
                                         {"10 % actuation noise, world seed 3", 1, kStep,
                                          kStep + "seed: 3\nactuation_noise_percent: 10\n"}});
  ResultsDoc().expect_states("With noise the figure lands at " + mean_range(runs) + ", against");
}

TEST(ResultsPoiMission, RobustnessToHalfTheStep) {
  const auto runs = expect_variant_rows(
      {{"half step (0.5 ms)", 1, kStep, "step_s: 0.0005\n"},
       {"half step, router and coordinator seed 2", 2, kStep, "step_s: 0.0005\n"}});
  ResultsDoc().expect_states("Halving the step gives " + mean_range(runs) + ", against");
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
