// A world refuses, when it configures, a robot its topics cannot carry whole (robot_state: 12
// rod ends, muscle_state and muscle_command: 24 muscles), instead of cutting it silently.
#include "components/world/topic_limits.hpp"

#include <gtest/gtest.h>

#include <string>

#include "sim/world/world_spec.hpp"

namespace icosa::components::world {
namespace {

sim::world::WorldSpec one_superball() {
  sim::world::RobotPlacement robot;
  robot.model = sim::model::load_model_preset("superball");
  sim::world::WorldSpec spec;
  spec.robots.push_back(robot);
  return spec;
}

std::string error_of(const sim::world::WorldSpec& spec) {
  const auto where = sim::config::YamlField::load_string("world_file: big.yaml\n", "mission.yaml")
                         .child("world_file");
  try {
    check_models_fit_topics(spec, {7}, where);
  } catch (const sim::config::ConfigError& error) {
    return error.what();
  }
  return "no error";
}

TEST(TopicLimits, ASuperballFits) { EXPECT_EQ(error_of(one_superball()), "no error"); }

TEST(TopicLimits, MoreNodesThanRobotStateCarriesAreRefused) {
  sim::world::WorldSpec spec = one_superball();
  spec.robots[0].model.nodes.push_back({0.0, 0.0, 0.0});
  const std::string message = error_of(spec);
  EXPECT_NE(message.find("mission.yaml:1:"), std::string::npos) << message;
  EXPECT_NE(message.find("robot 0 (robot_id 7)"), std::string::npos) << message;
  EXPECT_NE(message.find("model 'superball'"), std::string::npos) << message;
  EXPECT_NE(message.find("13 nodes"), std::string::npos) << message;
  EXPECT_NE(message.find("at most 12 rod ends"), std::string::npos) << message;
}

TEST(TopicLimits, MoreMusclesThanTheMuscleTopicsCarryAreRefused) {
  sim::world::WorldSpec spec = one_superball();
  spec.robots[0].model.muscles.push_back(spec.robots[0].model.muscles[0]);
  const std::string message = error_of(spec);
  EXPECT_NE(message.find("25 muscles"), std::string::npos) << message;
  EXPECT_NE(message.find("at most 24"), std::string::npos) << message;
}

}  // namespace
}  // namespace icosa::components::world
