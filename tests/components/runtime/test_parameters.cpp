#include "components/runtime/parameters.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "tests/components/runtime/config_error_text.hpp"

namespace icosa::components::runtime {
namespace {

Parameters runtime_params_from(const std::string& yaml) {
  return Parameters(sim::config::YamlField::load_string(yaml, "robots.yaml").child("params"));
}

TEST(Parameters, ReadsTypedValuesAndDefaults) {
  Parameters params = runtime_params_from(
      "params:\n  rate_hz: 12.5\n  robot_ids: [3, 4]\n  name: alpha\n  verbose: true\n");
  EXPECT_DOUBLE_EQ(params.get<double>("rate_hz", 1.0), 12.5);
  EXPECT_EQ(params.get<std::vector<std::uint32_t>>("robot_ids", {}),
            (std::vector<std::uint32_t>{3, 4}));
  EXPECT_EQ(params.get<std::string>("name", ""), "alpha");
  EXPECT_TRUE(params.get<bool>("verbose", false));
  EXPECT_EQ(params.get<int>("absent", 7), 7);
  EXPECT_NO_THROW(params.reject_unread());
}

TEST(Parameters, WrongTypeNamesFileLineAndField) {
  Parameters params = runtime_params_from("params:\n  other: 1\n  rate_hz: fast\n");
  const std::string message = config_error_of([&] { params.get<double>("rate_hz", 1.0); });
  EXPECT_NE(message.find("robots.yaml:3:"), std::string::npos) << message;
  EXPECT_NE(message.find("params.rate_hz"), std::string::npos) << message;
  EXPECT_NE(message.find("expected a number"), std::string::npos) << message;
  EXPECT_NE(message.find("'fast'"), std::string::npos) << message;
}

TEST(Parameters, NegativeValueIsNotAnUnsignedId) {
  Parameters params = runtime_params_from("params:\n  robot_ids: [1, -2]\n");
  const std::string message =
      config_error_of([&] { params.get<std::vector<std::uint32_t>>("robot_ids", {}); });
  EXPECT_NE(message.find("params.robot_ids[1]"), std::string::npos) << message;
}

TEST(Parameters, OutOfRangeIsRejected) {
  Parameters params = runtime_params_from("params:\n  rate_hz: -3\n");
  const std::string message =
      config_error_of([&] { params.get_in_range("rate_hz", 1.0, 0.1, 100.0); });
  EXPECT_NE(message.find("out of range"), std::string::npos) << message;
  EXPECT_NE(message.find("robots.yaml:2:"), std::string::npos) << message;
}

TEST(Parameters, MissingRequiredParameterIsNamed) {
  Parameters params = runtime_params_from("params:\n  a: 1\n");
  const std::string message = config_error_of([&] { params.require<int>("robot_count"); });
  EXPECT_NE(message.find("missing required parameter 'robot_count'"), std::string::npos) << message;
}

TEST(Parameters, UnreadKeyIsReportedAsUnknown) {
  Parameters params = runtime_params_from("params:\n  rate_hz: 2\n  rat_hz: 3\n");
  params.get<double>("rate_hz", 1.0);
  const std::string message = config_error_of([&] { params.reject_unread(); });
  EXPECT_NE(message.find("params.rat_hz"), std::string::npos) << message;
  EXPECT_NE(message.find("unknown parameter"), std::string::npos) << message;
  EXPECT_NE(message.find("rate_hz"), std::string::npos) << message;  // lists what is read
}

TEST(Parameters, MalformedYamlNamesFileAndLine) {
  const std::string message = config_error_of([] {
    sim::config::YamlField::load_string("params:\n  rate: 1\n  ids: [1, 2\n", "bad.yaml");
  });
  // yaml-cpp reports where it noticed: the end of the unclosed list.
  EXPECT_NE(message.find("bad.yaml:4:1: malformed YAML"), std::string::npos) << message;
}

TEST(Parameters, MissingFileIsOneClearMessage) {
  const std::string message =
      config_error_of([] { sim::config::YamlField::load_file("/nonexistent/mission.yaml"); });
  EXPECT_NE(message.find("/nonexistent/mission.yaml: cannot open file"), std::string::npos)
      << message;
}

}  // namespace
}  // namespace icosa::components::runtime
