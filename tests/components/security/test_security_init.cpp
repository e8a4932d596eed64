// The permissions documents `icosa security init` writes: the complement patterns that keep
// non-commanders off the real robots' partition, and the grants' shape.
#include <fnmatch.h>
#include <gtest/gtest.h>

#include "components/security/security_init.hpp"

namespace icosa::components::security {
namespace {

bool matches_any(const std::vector<std::string>& patterns, const std::string& partition) {
  for (const auto& pattern : patterns) {
    if (fnmatch(pattern.c_str(), partition.c_str(), 0) == 0) return true;
  }
  return false;
}

TEST(SecurityInit, PartitionPatternsMatchEverythingButTheRealRobots) {
  const auto patterns = all_partitions_but("real_robots");
  EXPECT_FALSE(matches_any(patterns, "real_robots"));
  for (const char* other : {"", "r", "real", "real_robot", "real_robotsX", "real_robots_2", "sim",
                            "sim_robots", "xreal_robots", "Real_robots", "real-robots"}) {
    EXPECT_TRUE(matches_any(patterns, other)) << "'" << other << "'";
  }
}

TEST(SecurityInit, OnlyNonCommandersGetTheRestrictedRuleFirst) {
  const auto now = std::chrono::system_clock::now();
  const std::string limited = permissions_xml("sim", false, "real_robots", now, now);
  const std::string commander = permissions_xml("boss", true, "real_robots", now, now);
  EXPECT_NE(limited.find("<subject_name>CN=sim</subject_name>"), std::string::npos);
  const auto restricted = limited.find("<topic>muscle_command</topic><topic>goal</topic>");
  const auto everything = limited.find("<topic>*</topic>");
  ASSERT_NE(restricted, std::string::npos);
  EXPECT_LT(restricted, everything);  // Fast DDS decides by the first matching rule.
  EXPECT_EQ(commander.find("muscle_command"), std::string::npos);
  EXPECT_NE(commander.find("<default>DENY</default>"), std::string::npos);
}

}  // namespace
}  // namespace icosa::components::security
