// `icosa sim` writes the final state and a trajectory, and rejects bad input.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/apps/cli_test_support.hpp"

namespace icosa::cli_testing {
namespace {

TEST(CliSim, WritesFinalStateAndTrajectory) {
  TemporaryDirectory out;
  const auto result =
      run_icosa({"sim", "--time", "0.5", "--rest-length", "3=0.8", "--out", out.path().string()});
  ASSERT_EQ(result.exit_code, 0) << describe(result);
  std::ifstream final_file(out.path() / "final.json");
  const auto state = nlohmann::json::parse(final_file);
  EXPECT_NEAR(state["time_s"].get<double>(), 0.5, 1e-9);
  const auto& robot = state["robots"][0];
  EXPECT_EQ(robot["model"], "superball");
  EXPECT_EQ(robot["nodes"].size(), 12u);
  ASSERT_EQ(robot["muscles"].size(), 24u);
  // Muscle 3 moved toward 0.8 m at 0.3 m/s from 0.9 m: 0.15 m in 0.5 s, so it is there.
  EXPECT_NEAR(robot["muscles"][3]["rest_length_m"].get<double>(), 0.8, 1e-9);
  EXPECT_TRUE(robot["energy_j"].contains("total"));
  std::ifstream csv(out.path() / "trajectory.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("time_s,robot,com_x_m", 0), 0u) << header;
  int rows = 0;
  for (std::string line; std::getline(csv, line);) rows += !line.empty();
  EXPECT_EQ(rows, 51) << "0.5 s at the default 0.01 s period, both ends";
}

// The comma-separated fields of `line`.
std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  return fields;
}

// The non-empty lines of a file.
std::vector<std::string> file_lines(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

TEST(CliSim, NodesFlagWritesEveryRodEndAtEverySample) {
  TemporaryDirectory out;
  const auto result = run_icosa(
      {"sim", "--time", "4", "--csv-period", "0.05", "--nodes", "--out", out.path().string()});
  ASSERT_EQ(result.exit_code, 0) << describe(result);
  const auto nodes = file_lines(out.path() / "nodes.csv");
  const auto trajectory = file_lines(out.path() / "trajectory.csv");
  ASSERT_GE(nodes.size(), 2u);
  const auto header = fields_of(nodes[0]);
  ASSERT_EQ(header.size(), 1u + 12u * 4u) << nodes[0];
  EXPECT_EQ(header[0], "time_s");
  EXPECT_EQ(header[1], "r0_n0_x");
  EXPECT_EQ(header[4], "r0_n0_contact");
  EXPECT_EQ(header[48], "r0_n11_contact");
  EXPECT_EQ(nodes.size(), trajectory.size()) << "one row per sample, as trajectory.csv (1 robot)";
  EXPECT_EQ(nodes.size(), 1u + 81u) << "4 s at 0.05 s, both ends";
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    const auto row = fields_of(nodes[i]);
    ASSERT_EQ(row.size(), header.size()) << "row " << i << ": " << nodes[i];
    EXPECT_EQ(row[0], fields_of(trajectory[i])[0]) << "same times as trajectory.csv";
  }
  // Settled on face 0: exactly 3 rod ends down, their end-cap centres at about
  // the rod radius (0.0175 m) above the floor, less the contact's sag.
  const auto last = fields_of(nodes.back());
  int down = 0;
  for (int n = 0; n < 12; ++n) {
    const std::string contact = last[1 + 4 * n + 3];
    ASSERT_TRUE(contact == "0" || contact == "1") << contact;
    if (contact == "1") {
      ++down;
      EXPECT_NEAR(std::stod(last[1 + 4 * n + 2]), 0.0175, 0.003) << "node " << n;
    } else {
      EXPECT_GT(std::stod(last[1 + 4 * n + 2]), 0.05) << "node " << n;
    }
  }
  EXPECT_EQ(down, 3) << nodes.back();
  EXPECT_EQ(fields_of(trajectory.back())[7], "0") << "base_face: " << trajectory.back();
  EXPECT_NE(result.out.find("nodes.csv"), std::string::npos) << result.out;
}

TEST(CliSim, NoNodesFileWithoutTheFlag) {
  TemporaryDirectory out;
  const auto result = run_icosa({"sim", "--time", "0.1", "--out", out.path().string()});
  ASSERT_EQ(result.exit_code, 0) << describe(result);
  EXPECT_FALSE(std::filesystem::exists(out.path() / "nodes.csv"));
}

TEST(CliSim, BadInputGivesOneLineAndExitCode2) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"sim", "--rest-length", "99=0.5"},
        std::vector<std::string>{"sim", "--face", "30"},
        std::vector<std::string>{"sim", "--model", "no-such-robot"},
        std::vector<std::string>{"sim", "--terrain", "moon"},
        std::vector<std::string>{"sim", "--world", "/nonexistent/world.yaml"}}) {
    const auto result = run_icosa(args);
    EXPECT_EQ(result.exit_code, 2) << describe(result);
    EXPECT_EQ(lines_of(result.err).size(), 1u) << describe(result);
  }
}

}  // namespace
}  // namespace icosa::cli_testing
