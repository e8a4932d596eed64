// World files: the ranges parse_world accepts (more in test_episode.cpp and
// test_terrain.cpp, which test world files beside episodes and terrain).
#include <gtest/gtest.h>

#include <string>

#include "sim/world/placement.hpp"
#include "sim/world/world_file.hpp"

namespace icosa::sim::world {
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
      const bool nan = std::string(bad) == ".nan";
      EXPECT_NE(message.find(nan ? "expected a finite number" : "must lie in [0, 300]"),
                std::string::npos)
          << message;
    }
  }
}

TEST(WorldFile, FaceTurnsAHullFaceDownAndYawTurnsAfterIt) {
  const WorldSpec spec = parse(
      "robots:\n  - {model: superball-openloop, face: equilateral}\n"
      "  - {model: superball-openloop, face: 3, yaw_deg: 90}\n  - {model: superball}\n");
  const model::TensegrityModel& model = spec.robots[0].model;
  EXPECT_EQ(spec.robots[0].orientation,
            face_down_orientation(model, first_equilateral_face(model)));
  EXPECT_EQ(spec.robots[1].orientation, with_yaw(face_down_orientation(model, 3), M_PI / 2));
  EXPECT_EQ(spec.robots[2].orientation, (std::array<double, 4>{1.0, 0.0, 0.0, 0.0}))
      << "no face: the model frame as given";
  for (const char* bad : {"20", "-1", "top"}) {
    try {
      parse(std::string("robots:\n  - {face: ") + bad + "}\n");
      ADD_FAILURE() << bad << " was accepted";
    } catch (const config::ConfigError& error) {
      EXPECT_NE(std::string(error.what()).find("robots[0].face'"), std::string::npos)
          << error.what();
    }
  }
}

}  // namespace
}  // namespace icosa::sim::world
