// docs/results.md's figures for the shipped flop-and-roll policy (config/policies/flop_roll.yaml),
// measured as the doc says: `icosa policy trials` (Figures 5.5-5.7, 5.15, the robustness
// table, the physical checks) and `icosa sim --policy ... --goal 100,0` (the replay).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <vector>

#include "tests/apps/cli_test_support.hpp"
#include "tests/apps/csv_table.hpp"
#include "tests/apps/results_doc.hpp"

namespace icosa::cli_testing {
namespace {

using icosa::testing::CommandResult;
using icosa::testing::read_text;

const std::string kPolicy = source("config/policies/flop_roll.yaml");

// `icosa policy trials` of the shipped policy, only `groups`; its trials.csv and summary.json.
struct Trials {
  CsvTable table;
  nlohmann::json summary;
};

Trials run_trials(const std::filesystem::path& out, const std::vector<std::string>& groups) {
  std::vector<std::string> args{"policy", "trials", kPolicy, "--out", out.string(), "--group"};
  args.insert(args.end(), groups.begin(), groups.end());
  const CommandResult run = run_icosa(args, {}, std::chrono::minutes(20));
  EXPECT_EQ(run.exit_code, 0) << describe(run);
  return {CsvTable(read_text(out / "trials.csv")),
          nlohmann::json::parse(read_text(out / "summary.json"))};
}

// "a / b / c" of `values` with one decimal.
std::string slashed(const std::vector<double>& values) {
  std::string out;
  for (const double v : values) out += (out.empty() ? "" : " / ") + fixed(v, 1);
  return out;
}

TEST(ResultsFlopRoll, TheReplayGainsWhatTheDocSays) {
  TemporaryDirectory dir;
  const CommandResult run = run_icosa({"sim", "--policy", kPolicy, "--goal", "100,0", "--tolerance",
                                       "0", "--time", "60", "--out", dir.path().string()},
                                      {}, std::chrono::minutes(5));
  ASSERT_EQ(run.exit_code, 0) << describe(run);
  const auto robot = nlohmann::json::parse(read_text(dir.path() / "final.json"))["robots"][0];
  const double gained = robot["distance_to_goal_m"]["start"].get<double>() -
                        robot["distance_to_goal_m"]["end"].get<double>();
  ResultsDoc().expect_states("gains " + fixed(gained, 2) + " m toward the goal (" +
                             fixed(robot["distance_m"].get<double>(), 2) + " m travelled");
}

TEST(ResultsFlopRoll, TwelveDirections) {
  TemporaryDirectory dir;
  const Trials trials = run_trials(dir.path(), {"directions"});
  const ResultsDoc doc;
  std::string gained = "| gained in 60 s (m) |", reached = "| 20 m goal reached at (s) |";
  // Issue 25: learning scores the gain toward the goal (5.2); Figures 5.5-5.7 measure the
  // distance from start to end. Both.
  std::string travelled = "| start to end in 60 s (m) |";
  double travelled_sum = 0.0, travelled_min = 1e9;
  for (const auto& row : trials.table.group("directions_far")) {
    gained += " " + fixed(row.number("gained_toward_goal_m"), 1) + " |";
    const double distance = row.number("distance_m");
    travelled += " " + fixed(distance, 1) + " |";
    travelled_sum += distance / 12.0;
    travelled_min = std::min(travelled_min, distance);
  }
  doc.expect_states(travelled);
  // Issue 25: what the gait costs (motor work, electrical energy per metre, battery range).
  const auto& energy = trials.summary.at("energy").at("directions_far");
  doc.expect_states("motor work " + fixed(energy.at("motor_work_j_per_m").get<double>(), 1) +
                    " J/m, electrical energy " +
                    fixed(energy.at("electrical_j_per_m").get<double>(), 1) + " J/m");
  doc.expect_states("rolls " + fixed(energy.at("range_km").get<double>(), 1) + " km on one charge");
  doc.expect_states("start to end " + fixed(travelled_sum, 1) + " m/min on average (weakest " +
                    fixed(travelled_min, 1) + ")");
  int missed = 0;
  for (const auto& row : trials.table.group("directions")) {
    const bool hit = row.number("reached") == 1.0;
    missed += hit ? 0 : 1;
    reached += " " + (hit ? fixed(row.number("reached_time_s"), 1) : std::string("-")) + " |";
  }
  doc.expect_states(gained);
  doc.expect_states(reached);
  doc.expect_states(count_word(missed, true) + " of the twelve 20 m goals were not reached");
}

TEST(ResultsFlopRoll, RobustnessTableAndPhysicalChecks) {
  TemporaryDirectory dir;
  const Trials trials =
      run_trials(dir.path(), {"targets", "terrain", "checks", "motor_speed", "impulses"});
  const CsvTable& t = trials.table;
  const ResultsDoc doc;
  const auto gained = [&](const std::string& group, const std::string& name) {
    return t.row(group, name).number("gained_toward_goal_m");
  };
  doc.expect_states(
      "It ends " +
      fixed(t.row("targets", "three targets, 20 s each").number("end_distance_to_goal_m"), 1) +
      " m from the third target.");
  doc.expect_states("| flat (the reference) | " + fixed(gained("terrain", "flat"), 1) + " |");
  const double uphill = gained("terrain", "incline 20 % uphill");
  doc.expect_states("| 20 % incline, uphill (policy learned on flat) | " + fixed(uphill, 1) +
                    ": rolls " + fixed(-uphill, 0) + " m down |");
  doc.expect_states("| hills up to 33 % (a map seed no learner saw) | " +
                    fixed(gained("terrain", "hills up to 33 %"), 1) + " |");
  doc.expect_states("| motors 0.1 / 0.05 / 0.02 m/s (learned at 0.2) | " +
                    slashed({gained("motor_speed", "0.10 m/s"), gained("motor_speed", "0.05 m/s"),
                             gained("motor_speed", "0.02 m/s")}) +
                    " |");
  std::string faces;
  for (const char* speed : {"0.20 m/s", "0.10 m/s", "0.05 m/s", "0.02 m/s"}) {
    faces += (faces.empty()                      ? ""
              : std::string(speed) == "0.02 m/s" ? " and "
                                                 : ", ") +
             fixed(t.row("motor_speed", speed).number("faces_entered"), 0);
  }
  doc.expect_states(faces + " faces entered");
  doc.expect_states("| two 30 N s sideways pushes at 20 s and 40 s | " +
                    fixed(gained("impulses", "two sideways pushes"), 1) + " |");

  const nlohmann::json& flat = trials.summary["physical"]["terrain: flat"];
  doc.expect_states("Tension peaks at " + fixed(flat["max_tension_n"].get<double>(), 0) + " N");
  doc.expect_states(
      "slide in " + fixed(100.0 * flat["slipping_fraction_of_loaded_contacts"].get<double>(), 0) +
      " % of their loaded steps, carrying " +
      fixed(100.0 * flat["slipping_fraction_of_load"].get<double>(), 0) +
      " % of the load: " + fixed(flat["slip_distance_m"].get<double>(), 1) + " m of sliding for " +
      fixed(flat["distance_m"].get<double>(), 1) + " m rolled");
  doc.expect_states("End caps sink at most " +
                    fixed(1000.0 * flat["deepest_penetration_m"].get<double>(), 0) + " mm");
  EXPECT_EQ(flat["shaft_contact_steps"].get<long>(), 0) << "No rod's shaft touches the ground.";
  const double steps = 60.0 / 0.001;  // the policy's world steps at 1 ms
  doc.expect_states("Rods touch each other in " +
                    fixed(100.0 * flat["rod_contact_steps"].get<double>() / steps, 0) +
                    " % of the steps");
  const nlohmann::json& grippy = trials.summary["physical"]["checks: friction 1.5 / 1.2"];
  doc.expect_states("(friction 1.5/1.2, sliding " +
                    fixed(100.0 * grippy["slipping_fraction_of_load"].get<double>(), 0) +
                    " % of the load) it still makes " +
                    fixed(gained("checks", "friction 1.5 / 1.2"), 1) + " m");
  doc.expect_states("At half the step (0.5 ms) it makes " +
                    fixed(gained("checks", "half step"), 1) + " m");
  const nlohmann::json& incline = trials.summary["physical"]["terrain: incline 20 % uphill"];
  doc.expect_states("drives one end cap " +
                    fixed(1000.0 * incline["deepest_penetration_m"].get<double>(), 0) +
                    " mm into the slope and holds a muscle over its limit for " +
                    fixed(incline["time_over_tension_limit_s"].get<double>(), 1) + " s");
}

TEST(ResultsFlopRoll, AStoppedMotorAndActuationNoise) {
  TemporaryDirectory dir;
  const Trials trials = run_trials(dir.path(), {"disabled", "noise"});
  const ResultsDoc doc;
  std::vector<double> stopped;
  for (const auto& row : trials.table.group("disabled")) {
    stopped.push_back(row.number("gained_toward_goal_m"));
  }
  ASSERT_EQ(stopped.size(), 24u);
  double mean = 0.0;
  for (const double v : stopped) mean += v / static_cast<double>(stopped.size());
  doc.expect_states("| one motor stopped, each of the 24 | " +
                    fixed(*std::min_element(stopped.begin(), stopped.end()), 1) + "-" +
                    fixed(*std::max_element(stopped.begin(), stopped.end()), 1) + " (mean " +
                    fixed(mean, 1) + ") |");
  std::map<int, std::vector<double>> noise;
  for (const auto& row : trials.table.group("noise")) {
    noise[static_cast<int>(row.number("value"))].push_back(row.number("gained_toward_goal_m"));
  }
  doc.expect_states("| actuation noise 10 % (3 draws) | " + slashed(noise[10]) + " |");
  doc.expect_states("(10 %: " + slashed(noise[10]) + " m on world seeds 1-3)");
  for (const int level : {50, 100, 200}) {
    doc.expect_states("| noise " + std::to_string(level) + " % | " + slashed(noise[level]) + " |");
  }
}

}  // namespace
}  // namespace icosa::cli_testing
