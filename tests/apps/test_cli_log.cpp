// `icosa log` follows the topic `log` of a running container, with its filters.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/apps/cli_test_support.hpp"

namespace icosa::cli_testing {
namespace {

class CliLog : public ::testing::Test {
 protected:
  void SetUp() override {
    container_ = std::make_unique<BackgroundContainer>(fixture("logging_demo.yaml"));
    ASSERT_TRUE(container_->wait_until_running()) << container_->describe();
  }
  std::unique_ptr<BackgroundContainer> container_;
};

TEST_F(CliLog, FollowsAComponentsLines) {
  const auto result =
      run_icosa({"log", "--component", "monitor", "--count", "2", "--timeout", "10"});
  ASSERT_EQ(result.exit_code, 0) << describe(result);
  const auto lines = lines_of(result.out);
  ASSERT_EQ(lines.size(), 2u) << result.out;
  for (const auto& line : lines) {
    // "<stamp> info    <host>/<pid> monitor: ground_truth: ..."
    EXPECT_TRUE(contains(line, " info ")) << line;
    EXPECT_TRUE(contains(line, "/" + std::to_string(container_->pid()) + " monitor: ")) << line;
    EXPECT_TRUE(contains(line, "ground_truth")) << line;
  }
}

TEST_F(CliLog, JsonCarriesEveryField) {
  const auto result = run_icosa({"log", "--json", "--count", "1", "--timeout", "10"});
  ASSERT_EQ(result.exit_code, 0) << describe(result);
  const auto entry = nlohmann::json::parse(lines_of(result.out).at(0));
  EXPECT_EQ(entry["level"], "info");
  EXPECT_EQ(entry["component"], "monitor");
  EXPECT_GT(entry["stamp_s"].get<double>(), 1.7e9);  // a wall-clock container
  EXPECT_TRUE(contains(entry["node"], std::to_string(container_->pid())));
}

TEST_F(CliLog, FiltersDropOtherLevelsAndComponents) {
  // Only info lines flow: asking for warnings (or another component) finds none.
  const auto warnings = run_icosa({"log", "--level", "warning", "--count", "1", "--timeout", "2"});
  EXPECT_EQ(warnings.exit_code, 1) << describe(warnings);
  EXPECT_TRUE(contains(warnings.err, "no sample on 'log' within 2 s")) << warnings.err;
  const auto robots = run_icosa({"log", "--component", "robots", "--count", "1", "--timeout", "2"});
  EXPECT_EQ(robots.exit_code, 1) << describe(robots);
}

TEST(CliLogUsage, BadLevelIsAUsageError) {
  const auto result = run_icosa({"log", "--level", "loud"});
  EXPECT_EQ(result.exit_code, 2) << describe(result);
  EXPECT_TRUE(contains(result.err, "loud")) << result.err;
}

}  // namespace
}  // namespace icosa::cli_testing
