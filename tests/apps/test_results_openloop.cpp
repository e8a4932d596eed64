// docs/results.md's figures for the shipped open-loop policy (config/policies/openloop_roll.yaml),
// measured as the doc says: `icosa sim --policy` (the replay, other worlds) and `icosa policy
// analyze --time 60` (what the gait does, its physical checks, its robustness; the friction
// table).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numeric>
#include <vector>

#include "tests/apps/cli_test_support.hpp"
#include "tests/apps/csv_table.hpp"
#include "tests/apps/results_doc.hpp"

namespace icosa::cli_testing {
namespace {

using icosa::testing::CommandResult;
using icosa::testing::read_text;

const std::string kPolicy = source("config/policies/openloop_roll.yaml");

// `icosa sim --policy` of the shipped policy for 60 s (in `world_file` when given): robot 0's
// distance.
double replayed_distance(const std::filesystem::path& out, const std::string& world_file = "") {
  std::vector<std::string> args{"sim", "--policy", kPolicy, "--time", "60", "--out", out.string()};
  if (!world_file.empty()) args.insert(args.end(), {"--world", world_file});
  const CommandResult run = run_icosa(args, {}, std::chrono::minutes(5));
  EXPECT_EQ(run.exit_code, 0) << describe(run);
  return nlohmann::json::parse(read_text(out / "final.json"))["robots"][0]["distance_m"];
}

// config/worlds/roll_openloop.yaml with `extra` lines added (its last lines are its one robot's
// entry: indented lines go into it), in `dir`.
std::string world_with(const std::filesystem::path& dir, const std::string& name,
                       const std::string& extra) {
  return write_file(dir / name, read_text(source("config/worlds/roll_openloop.yaml")) + extra);
}

TEST(ResultsOpenLoop, TheReplayAndOtherWorlds) {
  TemporaryDirectory dir;
  const ResultsDoc doc;
  const double flat = replayed_distance(dir.path() / "flat");
  doc.expect_states("`distance_m` " + fmt::format("{}", flat));
  std::vector<std::string> noisy;
  for (const char* seed : {"2", "3"}) {
    const std::string world =
        world_with(dir.path(), std::string("seed") + seed + ".yaml",
                   std::string("seed: ") + seed + "\nactuation_noise_percent: 10\n");
    noisy.push_back(fixed(replayed_distance(dir.path() / seed, world), 2));
  }
  doc.expect_states("it rolls " + noisy[0] + " and " + noisy[1] + " m");
}

struct Analysis {
  CsvTable muscles, timeline, robustness;
  nlohmann::json summary;
};

// `icosa policy analyze --time 60` of the shipped policy, with `extra` arguments, into `out`:
// its summary.json.
nlohmann::json analyzed_summary(const std::filesystem::path& out,
                                const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args{"policy", "analyze", kPolicy,     "--time",
                                "60",     "--out",   out.string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const CommandResult run = run_icosa(args, {}, std::chrono::minutes(20));
  EXPECT_EQ(run.exit_code, 0) << describe(run);
  return nlohmann::json::parse(read_text(out / "summary.json"));
}

Analysis analyze(const std::filesystem::path& out) {
  nlohmann::json summary = analyzed_summary(out);
  return {CsvTable(read_text(out / "muscles.csv")), CsvTable(read_text(out / "timeline.csv")),
          CsvTable(read_text(out / "robustness.csv")), std::move(summary)};
}

// The friction table: the sampled episode alone (`--episode-only`, whose distance is `icosa sim
// --policy`'s) in config/worlds/roll_openloop.yaml, its ground's friction changed but for the
// preset's row: the distance and the share of the load on sliding rod ends.
TEST(ResultsOpenLoop, TheFrictionTable) {
  TemporaryDirectory dir;
  const ResultsDoc doc;
  for (const auto& [friction, figure] : std::vector<std::pair<std::string, std::string>>{
           {"0.8 / 0.6", "0.8, dynamic_friction: 0.6"},
           {"1.0 / 0.8 (the preset)", ""},
           {"1.5 / 1.2", "1.5, dynamic_friction: 1.2"},
           {"2.0 / 1.6", "2.0, dynamic_friction: 1.6"}}) {
    const std::string name = "friction_" + friction.substr(0, 3);
    const std::string world = world_with(
        dir.path(), name + ".yaml",
        figure.empty() ? ""
                       : "    model_overrides: {contact: {static_friction: " + figure + "}}\n");
    const nlohmann::json summary =
        analyzed_summary(dir.path() / name, {"--world", world, "--episode-only"});
    doc.expect_states(
        "| " + friction + " | " + fixed(summary["distance_m"].get<double>(), 2) + " m | " +
        fixed(100.0 * summary["physical"]["slipping_fraction_of_load"].get<double>(), 0) + " % |");
  }
}

std::vector<double> column(const CsvTable& table, const std::string& name) {
  std::vector<double> out;
  for (const auto& row : table.rows()) out.push_back(row.number(name));
  return out;
}

double mean_of(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}
double min_of(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }
double max_of(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }

// The three muscles of narrowest (or widest) signal range, as "a, b, c", and that range.
std::pair<double, std::string> extreme_ranges(const CsvTable& muscles, bool widest) {
  std::vector<std::pair<double, int>> ranges;
  for (const auto& row : muscles.rows()) {
    ranges.emplace_back(row.number("signal_max_m") - row.number("signal_min_m"),
                        static_cast<int>(row.number("muscle")));
  }
  std::stable_sort(ranges.begin(), ranges.end(), [widest](const auto& a, const auto& b) {
    return widest ? a.first > b.first : a.first < b.first;
  });
  return {ranges[0].first,
          fmt::format("{}, {}, {}", ranges[0].second, ranges[1].second, ranges[2].second)};
}

TEST(ResultsOpenLoop, WhatTheGaitDoesItsChecksAndItsRobustness) {
  TemporaryDirectory dir;
  const Analysis a = analyze(dir.path());
  const ResultsDoc doc;
  const auto [narrow, narrow_muscles] = extreme_ranges(a.muscles, false);
  const auto [wide, wide_muscles] = extreme_ranges(a.muscles, true);
  doc.expect_states(fixed(min_of(column(a.muscles, "signal_min_m")), 2) + "-" +
                    fixed(max_of(column(a.muscles, "signal_max_m")), 2) +
                    " m; the narrowest ranges are " + fixed(narrow, 2) + " m (muscles " +
                    narrow_muscles + "), the widest " + fixed(wide, 2) + " m (muscles " +
                    wide_muscles + ")");
  doc.expect_states("mean rest " + fixed(mean_of(column(a.muscles, "mean_rest_length_m")), 3) +
                    " m, mean actual " + fixed(mean_of(column(a.muscles, "mean_length_m")), 3) +
                    " m");
  const auto tension = column(a.timeline, "mean_tension_n");
  doc.expect_states("mean " + fixed(a.summary["mean_tension_n"].get<double>(), 0) + " N (" +
                    fixed(min_of(tension), 0) + "-" + fixed(max_of(tension), 0) +
                    " N over time), peaks of " +
                    fixed(a.summary["max_tension_n"].get<double>(), 0) + " N");
  const auto kinetic = column(a.timeline, "kinetic_j");
  doc.expect_states("mean " + fixed(mean_of(kinetic), 1) + " J, peaks of " +
                    fixed(max_of(kinetic), 0) + " J");
  const auto power = column(a.muscles, "mean_motor_power_w");
  doc.expect_states(fixed(min_of(power), 1) + "-" + fixed(max_of(power), 1) + " W per muscle, " +
                    fixed(mean_of(power), 2) + " W on average (" +
                    fixed(mean_of(column(a.timeline, "motor_power_w")), 0) + " W for all 24)");
  const auto stopped = column(a.muscles, "motor_stopped_distance_m");
  const auto cut = column(a.muscles, "cable_cut_distance_m");
  const auto still_rolling =
      std::count_if(stopped.begin(), stopped.end(), [](double d) { return d >= 30.0; });
  doc.expect_states("motor stopped: " + fixed(min_of(stopped), 1) + "-" +
                    fixed(max_of(stopped), 1) + " m (mean " + fixed(mean_of(stopped), 1) + " m), " +
                    std::to_string(still_rolling) + " of 24 muscles still give 30 m or more; " +
                    "cable cut: " + fixed(min_of(cut), 1) + "-" + fixed(max_of(cut), 1) +
                    " m (mean " + fixed(mean_of(cut), 1) + " m)");

  const nlohmann::json& p = a.summary["physical"];
  const double steps = 60.0 / 0.001;  // the policy's world steps at 1 ms
  doc.expect_states("above the 150 N motor limit " +
                    fixed(100.0 * p["time_over_tension_limit_s"].get<double>() / 60.0, 0) +
                    " % of the time");
  doc.expect_states("An end cap sinks at most " +
                    fixed(1000.0 * p["deepest_penetration_m"].get<double>(), 1) + " mm");
  const long rod_steps = p["rod_contact_steps"];
  doc.expect_states(fmt::format("Two rods touch during {},{:03d} steps ({} s in all)",
                                rod_steps / 1000, rod_steps % 1000,
                                fixed(static_cast<double>(rod_steps) * 60.0 / steps, 1)));
  EXPECT_EQ(p["shaft_contact_steps"].get<long>(), 0) << "No rod shaft touches the ground.";
  doc.expect_states(
      "slide " + fixed(100.0 * p["slipping_fraction_of_loaded_contacts"].get<double>(), 0) +
      " % of the time. They carry " +
      fixed(100.0 * p["slipping_fraction_of_load"].get<double>(), 0) +
      " % of the load while they slide, and slide " + fixed(p["slip_distance_m"].get<double>(), 1) +
      " m in all while the robot rolls " + fixed(a.summary["distance_m"].get<double>(), 1) + " m");

  std::string row = "|";
  for (const auto& r : a.robustness.rows()) {
    const double runs = r.number("runs");
    std::string cell = fixed(r.number("mean_m"), 2) + " m";
    if (runs > 1) {
      cell += " (" + fixed(r.number("min_m"), 2) + "-" + fixed(r.number("max_m"), 2) + ")";
    }
    if (r.number("incline_grade") != 0.0)
      cell += " (" + fixed(r.number("flat_same_turn_m"), 2) + ")";
    row += " " + cell + " |";
  }
  doc.expect_states(row);
}

}  // namespace
}  // namespace icosa::cli_testing
