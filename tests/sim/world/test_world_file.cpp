// World files: the ranges parse_world accepts (more in test_episode.cpp and
// test_terrain.cpp, which test world files beside episodes and terrain).
#include <gtest/gtest.h>

#include <string>

#include "sim/world/world_file.hpp"

namespace icosa::sim {
namespace {

WorldSpec parse(const std::string& text) {
  return parse_world(config::YamlField::load_string(text, "w.yaml"));
}

TEST(WorldFile, ActuationNoiseGoesUpTo300Percent) {
  EXPECT_DOUBLE_EQ(parse("robots: [{}]\n").actuation_noise_percent, 0.0);
  // 5.3.5 runs the flop-and-roll policy with up to 300 % actuation noise.
  for (const double percent : {0.0, 30.0, 100.0, 250.0, 300.0}) {
    const std::string text =
        "robots: [{}]\nactuation_noise_percent: " + std::to_string(percent) + "\n";
    EXPECT_DOUBLE_EQ(parse(text).actuation_noise_percent, percent) << percent;
  }
  for (const char* bad : {"-1", "300.5", "1000", ".nan"}) {
    try {
      parse(std::string("robots: [{}]\nactuation_noise_percent: ") + bad + "\n");
      ADD_FAILURE() << bad << " was accepted";
    } catch (const config::ConfigError& error) {
      const std::string message = error.what();
      EXPECT_EQ(message.rfind("w.yaml:2:", 0), 0u) << message;
      EXPECT_NE(message.find("'actuation_noise_percent'"), std::string::npos) << message;
      EXPECT_NE(message.find("must lie in [0, 300]"), std::string::npos) << message;
    }
  }
}

}  // namespace
}  // namespace icosa::sim
