// `icosa sim` writes the final state and a trajectory, and rejects bad input.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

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
