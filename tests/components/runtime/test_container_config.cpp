#include "components/runtime/container_config.hpp"

#include <gtest/gtest.h>

#include <string>

namespace icosa::components::runtime {
namespace {

ContainerConfig parse(const std::string& yaml) {
  return parse_container_config(sim::config::YamlField::load_string(yaml, "mission.yaml"));
}

std::string error_of(const std::string& yaml) {
  try {
    parse(yaml);
  } catch (const sim::config::ConfigError& error) {
    return error.what();
  }
  return "no error";
}

TEST(ContainerConfig, ParsesComponentsClockAndDomain) {
  const ContainerConfig config = parse(
      "domain_id: 42\npartitions: [fleet]\nclock: sim\ncomponents:\n"
      "  - type: demo_robot\n    params: {rate_hz: 5}\n  - type: flow_monitor\n    name: mon\n");
  EXPECT_EQ(config.participant.domain_id, 42);
  EXPECT_EQ(config.participant.partitions, std::vector<std::string>{"fleet"});
  EXPECT_EQ(config.clock, ClockSource::sim);
  ASSERT_EQ(config.components.size(), 2u);
  EXPECT_EQ(config.components[0].name, "demo_robot");  // name defaults to type
  EXPECT_TRUE(config.components[0].params.defined());
  EXPECT_EQ(config.components[1].name, "mon");
}

TEST(ContainerConfig, MistypedTopLevelKeyIsNamed) {
  const std::string message = error_of("compnents:\n  - type: a\n");
  EXPECT_NE(message.find("mission.yaml:1:1: field 'compnents': unknown field"), std::string::npos)
      << message;
}

TEST(ContainerConfig, MistypedEntryKeyIsNamedWithItsPath) {
  const std::string message = error_of("components:\n  - type: a\n    parmas: {}\n");
  EXPECT_NE(message.find("mission.yaml:3:"), std::string::npos) << message;
  EXPECT_NE(message.find("components[0].parmas"), std::string::npos) << message;
}

TEST(ContainerConfig, DomainOutOfRangeNamesTheField) {
  const std::string message = error_of("domain_id: 300\ncomponents: []\n");
  EXPECT_NE(message.find("mission.yaml:1:"), std::string::npos) << message;
  EXPECT_NE(message.find("0-232"), std::string::npos) << message;
}

TEST(ContainerConfig, DuplicateNamesAndMissingTypeAreRejected) {
  EXPECT_NE(
      error_of("components:\n  - type: a\n  - type: a\n").find("duplicate component name 'a'"),
      std::string::npos);
  EXPECT_NE(error_of("components:\n  - name: x\n").find("missing 'type:'"), std::string::npos);
}

TEST(ContainerConfig, BadClockAndWrongShapesAreRejected) {
  EXPECT_NE(error_of("clock: moon\ncomponents: []\n").find("unknown clock 'moon'"),
            std::string::npos);
  EXPECT_NE(error_of("components: {a: 1}\n").find("expected a list"), std::string::npos);
  EXPECT_NE(error_of("").find("empty"), std::string::npos);
  EXPECT_NE(error_of("components:\n  - type: a\n    params: [1, 2]\n").find("expected a mapping"),
            std::string::npos);
}

}  // namespace
}  // namespace icosa::components::runtime
