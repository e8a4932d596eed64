#include "components/runtime/robot_ids_parameter.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "tests/components/runtime/config_error_text.hpp"

namespace icosa::components::runtime {
namespace {

using Ids = std::vector<std::uint32_t>;

Parameters params_from(const std::string& yaml) {
  return Parameters(sim::config::YamlField::load_string(yaml, "team.yaml").child("params"));
}

// The error read_robot_ids gives for `yaml`, or "no error".
std::string error_of(const std::string& yaml) {
  Parameters params = params_from(yaml);
  return config_error_of([&] { read_robot_ids(params); });
}

TEST(RobotIdsParameter, ReadsTheListedIdsInOrder) {
  Parameters params = params_from("params:\n  robot_ids: [7, 0, 4294967295]\n");
  EXPECT_EQ(read_robot_ids(params), (Ids{7, 0, 4294967295u}));
  EXPECT_NO_THROW(params.reject_unread());
}

TEST(RobotIdsParameter, AnAbsentListIsTheDefaultAndCountsAsRead) {
  Parameters params = params_from("params:\n  rate_hz: 2\n");
  EXPECT_EQ(read_robot_ids(params, "robot_ids", Ids{0, 1}), (Ids{0, 1}));
  EXPECT_EQ(read_robot_ids(params, "lockstep_robot_ids"), Ids{});
  params.get<double>("rate_hz", 1.0);
  EXPECT_NO_THROW(params.reject_unread());
}

TEST(RobotIdsParameter, EveryComponentRefusesTheSameMistakes) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"robot_ids: []", "lists no robot id"},
      {"robot_ids: [1, 2, 1]", "robot id 1 listed twice"},
      {"robot_ids: [1, -2]", "params.robot_ids[1]"},
      {"robot_ids: [4294967296]", "params.robot_ids[0]"},
      {"robot_ids: [1.5]", "params.robot_ids[0]"},
      {"robot_ids: 3", "params.robot_ids"},
  };
  for (const auto& [yaml, expected] : cases) {
    const std::string message = error_of("params:\n  " + yaml + "\n");
    EXPECT_NE(message.find(expected), std::string::npos) << yaml << ": " << message;
    EXPECT_NE(message.find("team.yaml:2:"), std::string::npos) << yaml << ": " << message;
  }
}

TEST(RobotIdsParameter, ADuplicateIsNamedWhereItStands) {
  const std::string message = error_of("params:\n  robot_ids: [1, 2, 1]\n");
  EXPECT_NE(message.find("params.robot_ids[2]"), std::string::npos) << message;
}

}  // namespace
}  // namespace icosa::components::runtime
