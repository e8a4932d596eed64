#pragma once
// The shipped POI mission (config/missions/poi_mission.yaml, and its abstraction
// poi_mission_abstract.yaml) run to its end as scripts/reproduce-missions.sh runs it, and its
// figures written as docs/results.md writes them: for the tests of docs/results.md's POI
// mission section (test_results_poi_*.cpp, one binary each so that they run side by side).
#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/apps/cli_test_support.hpp"
#include "tests/apps/csv_table.hpp"
#include "tests/apps/results_doc.hpp"

namespace icosa::cli_testing {

struct MissionFigures {
  int at_end = 0, ever = 0;
  double mean_observed = 0.0;  // over the timeline's samples
  std::size_t fewest_assignments = 0, most_assignments = 0;
  int replans = 0;
};

// The shipped mission `name` with its seeds set to `seed` (and its world file `world` instead
// of config/worlds/poi_field.yaml, when given), run to its end in `dir` (made here), on the
// state `state` says (`icosa run --state`; empty: the file's, estimated).
inline MissionFigures run_mission(const std::string& name, int seed,
                                  const std::filesystem::path& dir, const std::string& world = "",
                                  const std::string& state = "") {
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
    // Each edit replaces the first use left: the world's, the estimator's, the router's, the
    // scorer's.
    for (int component = 0; component < 4; ++component) {
      edits.push_back(
          {"world_file: " + source("config/worlds/poi_field.yaml"), "world_file: " + world});
    }
  }
  const std::string mission = shipped_mission(name, dir, summary, edits);
  std::vector<std::string> args{"run", mission, "--duration", "900"};
  if (!state.empty()) args.insert(args.end(), {"--state", state});
  const icosa::testing::CommandResult run = run_icosa(args, {}, std::chrono::minutes(15));
  EXPECT_EQ(run.exit_code, 0) << describe(run);
  const auto json = nlohmann::json::parse(icosa::testing::read_text(summary));
  MissionFigures f;
  f.at_end = json["pois_observed_at_end"];
  f.ever = json["pois_ever_observed"];
  f.replans = json.value("replans", 0);
  const CsvTable timeline(icosa::testing::read_text(dir / "summary_timeline.csv"));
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
inline std::string table_row(const std::string& label, const std::vector<MissionFigures>& runs,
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
inline std::string variant_row(const std::string& label, const MissionFigures& f) {
  return "| " + label + " | " + std::to_string(f.at_end) + " | " + std::to_string(f.ever) + " | " +
         fixed(f.mean_observed, 2) + " | " + std::to_string(f.replans) + " |";
}

// "2.29-3.36": the lowest and the highest mean observed over time of `runs`.
inline std::string mean_range(const std::vector<MissionFigures>& runs) {
  const auto [low, high] = std::minmax_element(
      runs.begin(), runs.end(),
      [](const auto& a, const auto& b) { return a.mean_observed < b.mean_observed; });
  return fixed(low->mean_observed, 2) + "-" + fixed(high->mean_observed, 2);
}

// "How robust these figures are": the Simbody mission on the ground-truth state (the physics'
// robustness, apart from the estimator's), its world file
// (config/worlds/poi_field.yaml) with `from` replaced by `to`, and seeds `seed` (the
// coordinator's and the router's).
struct Variant {
  std::string label;
  int seed = 1;
  std::string from, to;
};

// Each variant run to its end: its row of the table. The figures of all of them, in order.
inline std::vector<MissionFigures> expect_variant_rows(const std::vector<Variant>& variants) {
  TemporaryDirectory dir;
  const ResultsDoc doc;
  const std::string field = icosa::testing::read_text(source("config/worlds/poi_field.yaml"));
  std::vector<MissionFigures> runs;
  for (std::size_t v = 0; v < variants.size(); ++v) {
    const auto variant_dir = dir.path() / ("variant" + std::to_string(v));
    std::filesystem::create_directories(variant_dir);  // for its world file
    std::string world = field;
    const auto at = world.find(variants[v].from);
    EXPECT_NE(at, std::string::npos) << variants[v].from;
    if (at != std::string::npos) world.replace(at, variants[v].from.size(), variants[v].to);
    runs.push_back(run_mission("poi_mission", variants[v].seed, variant_dir,
                               write_file(variant_dir / "poi_field.yaml", world), "ground_truth"));
    doc.expect_states(variant_row(variants[v].label, runs.back()));
  }
  return runs;
}

inline const std::string kStep = "step_s: 0.001\n";

}  // namespace icosa::cli_testing
