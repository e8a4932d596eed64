// `icosa ris`: Table 6.1 for the bar problem, its CSV/JSON, the multirobot files, bad input.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/apps/cli_test_support.hpp"

namespace icosa::cli_testing {
namespace {

TEST(CliRis, BarPrintsTheDiagonalTableForD) {
  TemporaryDirectory out;
  const auto result = run_icosa({"ris", "bar", "--out", out.path().string()});
  ASSERT_EQ(result.exit_code, 0) << describe(result);
  const auto lines = lines_of(result.out);
  // The header row, then one row per day: + only on the diagonal.
  const std::vector<std::string> days{"M", "T", "W", "Th", "F", "S", "Su"};
  std::size_t header = 0;
  while (header < lines.size() && lines[header].find("M  T  W Th  F  S Su") == std::string::npos) {
    ++header;
  }
  ASSERT_LT(header + 7, lines.size()) << result.out;
  for (std::size_t d = 0; d < 7; ++d) {
    std::istringstream row(lines[header + 1 + d]);
    std::string label;
    row >> label;
    EXPECT_EQ(label, days[d]);
    for (std::size_t c = 0; c < 7; ++c) {
      std::string mark;
      row >> mark;
      EXPECT_EQ(mark, c == d ? "+" : "-") << lines[header + 1 + d];
    }
  }
  std::ifstream csv(out.path() / "bar_ris.csv");
  std::string first, second;
  std::getline(csv, first);
  std::getline(csv, second);
  EXPECT_EQ(first, "day,M,T,W,Th,F,S,Su");
  EXPECT_EQ(second, "M,+,-,-,-,-,-,-");
  std::ifstream json_file(out.path() / "bar_ris.json");
  const auto json = nlohmann::json::parse(json_file);
  EXPECT_EQ(json["reward"], "D");
  EXPECT_EQ(json["ris"]["Th"], nlohmann::json::array({"Th"}));
  EXPECT_NEAR(json["information_fraction"].get<double>(), 1.0 / 7.0, 1e-9);
}

TEST(CliRis, BarWithGlobalRewardIsAllPlus) {
  const auto result = run_icosa({"ris", "bar", "--reward", "G", "--capacity", "3"});
  ASSERT_EQ(result.exit_code, 0) << describe(result);
  EXPECT_NE(result.out.find("Su   +  +  +  +  +  +  +"), std::string::npos) << result.out;
  EXPECT_EQ(result.out.find(" - "), std::string::npos) << result.out;
}

TEST(CliRis, MultirobotWritesJsonAndCsv) {
  TemporaryDirectory out;
  const auto result = run_icosa({"ris", "multirobot", "--layout", "concentrated", "--pois", "30",
                                 "--size", "40", "--beta", "6", "--cell", "2", "--agent-x", "28",
                                 "--agent-y", "28", "--no-plot", "--out", out.path().string()});
  ASSERT_EQ(result.exit_code, 0) << describe(result);
  std::ifstream json_file(out.path() / "ris_concentrated.json");
  const auto json = nlohmann::json::parse(json_file);
  EXPECT_EQ(json["locations"], 400);
  EXPECT_GT(json["ris_cells"].get<int>(), 0) << "the agent stands in the POI cluster";
  EXPECT_EQ(json["pois"].size(), 30u);
  EXPECT_TRUE(std::filesystem::exists(out.path() / "ris_concentrated_pois.csv"));
  EXPECT_TRUE(std::filesystem::exists(out.path() / "ris_concentrated_cells.csv"));
}

TEST(CliRis, BadInputGivesOneLineAndExitCode2) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"ris", "bar", "--reward", "X"},
        std::vector<std::string>{"ris", "bar", "--capacity", "-2"},
        std::vector<std::string>{"ris", "multirobot", "--layout", "ring", "--out", "/tmp/x"},
        std::vector<std::string>{"ris", "multirobot", "--no-plot"},
        std::vector<std::string>{"ris"}}) {
    const auto result = run_icosa(args);
    EXPECT_EQ(result.exit_code, 2) << describe(result);
    EXPECT_EQ(lines_of(result.err).size(), 1u) << describe(result);
  }
}

}  // namespace
}  // namespace icosa::cli_testing
