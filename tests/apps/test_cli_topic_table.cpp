// The topic table (components/runtime/topic_table.hpp) is the one source: `icosa topic types`
// lists it, and docs/runtime.md's table is exactly its markdown.
#include <gtest/gtest.h>

#include "tests/apps/cli_test_support.hpp"

namespace icosa::cli_testing {
namespace {

TEST(CliTopicTable, DocsShowTheTableTheCatalogGenerates) {
  const auto generated = run_icosa({"topic", "types", "--markdown"});
  ASSERT_EQ(generated.exit_code, 0) << describe(generated);
  const std::string docs =
      icosa::testing::read_text(std::string(ICOSA_SOURCE_DIR) + "/docs/runtime.md");
  const std::string begin = "<!-- topic-table:";
  const std::string end = "<!-- end topic-table -->";
  const auto from = docs.find('\n', docs.find(begin));
  const auto to = docs.find(end);
  ASSERT_NE(docs.find(begin), std::string::npos);
  ASSERT_NE(to, std::string::npos);
  EXPECT_EQ(docs.substr(from + 1, to - from - 1), generated.out)
      << "docs/runtime.md's topic table is stale: paste `icosa topic types --markdown` there";
}

TEST(CliTopicTable, TypesListsEveryTopicWithItsKeyAndPreset) {
  const auto listed = run_icosa({"topic", "types"});
  ASSERT_EQ(listed.exit_code, 0) << describe(listed);
  const auto lines = lines_of(listed.out);
  EXPECT_EQ(lines.size(), 16u) << listed.out;
  bool robot_state = false, log = false, world_map = false, end_caps = false;
  for (const auto& line : lines) {
    robot_state =
        robot_state || (line.rfind("robot_state ", 0) == 0 && contains(line, "RobotState") &&
                        contains(line, "robot_id") && contains(line, "sensor_data"));
    log = log || (line.rfind("log ", 0) == 0 && contains(line, "LogEntry"));
    end_caps = end_caps || (line.rfind("end_cap_sensors ", 0) == 0 &&
                            contains(line, "robot_id, end_cap") && contains(line, "sensor_data"));
    world_map = world_map || (line.rfind("world_map ", 0) == 0 && contains(line, "latched"));
  }
  EXPECT_TRUE(world_map) << listed.out;
  EXPECT_TRUE(robot_state) << listed.out;
  EXPECT_TRUE(log) << listed.out;
  EXPECT_TRUE(end_caps) << listed.out;
}

}  // namespace
}  // namespace icosa::cli_testing
