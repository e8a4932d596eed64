// World files: the ranges parse_world accepts (more in test_episode.cpp and
// test_terrain.cpp, which test world files beside episodes and terrain).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/geometry/vec3_math.hpp"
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

// Issue 25: a face turned "down" stood vertically on a slope, so a robot could not be set down
// flat on one. On terrain the face lies against the ground under the robot.
TEST(WorldFile, OnASlopeTheFaceLiesAgainstTheGround) {
  const WorldSpec spec = parse(
      "terrain: {type: incline, angle_deg: 11.31}\n"
      "robots:\n  - {model: superball, position_m: [0, 0, 0.8], face: 2, yaw_deg: 30}\n");
  const model::TensegrityModel& model = spec.robots[0].model;
  const auto& q = spec.robots[0].orientation;
  // The face's outward direction (its centroid from the centre), turned by the orientation.
  geometry::Vec3 c;
  for (const int n : model.hull_faces[2].nodes) {
    c.x += model.nodes[n].x / 3.0;
    c.y += model.nodes[n].y / 3.0;
    c.z += model.nodes[n].z / 3.0;
  }
  const double length = std::sqrt(c.x * c.x + c.y * c.y + c.z * c.z);
  const geometry::Vec3 out = rotate(q, geometry::Vec3{c.x / length, c.y / length, c.z / length});
  const geometry::Vec3 up = spec.terrain->normal(0.0, 0.0);
  EXPECT_GT(up.x * up.x + up.y * up.y, 0.01) << "the incline tilts the ground";
  EXPECT_NEAR(out.x, -up.x, 1e-12);
  EXPECT_NEAR(out.y, -up.y, 1e-12);
  EXPECT_NEAR(out.z, -up.z, 1e-12);
  // On flat ground, exactly the face turned down (every shipped world is flat).
  EXPECT_EQ(parse("robots:\n  - {model: superball, face: 2}\n").robots[0].orientation,
            face_down_orientation(model, 2));
}

}  // namespace
}  // namespace icosa::sim::world
