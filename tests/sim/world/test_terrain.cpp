// Terrains: random hills with a set maximum grade, static obstacles, their
// world-file keys, and a robot resting on a box.
#include "sim/world/terrain.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "sim/config/yaml_field.hpp"
#include "sim/world/world_file.hpp"
#include "tests/sim/world/world_fixtures.hpp"

namespace icosa::sim::world {
namespace {

constexpr double kDeg = M_PI / 180.0;

HillsSpec hills(double grade_deg, std::uint64_t seed, double extent = 20.0, double radius = 3.0) {
  HillsSpec spec;
  spec.max_grade_rad = grade_deg * kDeg;
  spec.seed = seed;
  spec.extent_m = extent;
  spec.hill_radius_m = radius;
  return spec;
}

// |grad h| from central differences of height() alone.
double fd_slope(const Terrain& t, double x, double y, double& hx, double& hy) {
  constexpr double e = 1e-6;
  hx = (t.height(x + e, y) - t.height(x - e, y)) / (2 * e);
  hy = (t.height(x, y + e) - t.height(x, y - e)) / (2 * e);
  return std::hypot(hx, hy);
}

using geometry::norm;

TEST(Terrain, HillsReachTheirMaximumGradeAndNeverExceedIt) {
  struct Case {
    double grade_deg;
    std::uint64_t seed;
    double extent, radius;
  };
  for (const Case c :
       {Case{10.0, 3, 20.0, 3.0}, Case{20.0, 7, 20.0, 3.0}, Case{5.0, 11, 12.0, 1.5}}) {
    const HillsTerrain terrain(hills(c.grade_deg, c.seed, c.extent, c.radius));
    // A grid 40 times finer than a hill: the steepest point is missed by
    // well under 1% of the slope.
    const double step = c.radius / 40.0;
    double steepest = 0.0, highest = 0.0;
    for (double y = -0.5 * c.extent; y <= 0.5 * c.extent; y += step) {
      for (double x = -0.5 * c.extent; x <= 0.5 * c.extent; x += step) {
        double hx, hy;
        steepest = std::max(steepest, fd_slope(terrain, x, y, hx, hy));
        highest = std::max(highest, std::abs(terrain.height(x, y)));
      }
    }
    const double wanted = std::tan(c.grade_deg * kDeg);
    EXPECT_GT(steepest, 0.98 * wanted) << "seed " << c.seed << ": the grade is reached";
    EXPECT_LT(steepest, 1.001 * wanted) << "seed " << c.seed << ": and never exceeded";
    EXPECT_GT(highest, 0.1 * c.radius * wanted) << "hills, not a flat plane";
    EXPECT_GE(terrain.hill_count(), 3u);
  }
}

TEST(Terrain, HillNormalIsTheUnitNormalOfTheHeightField) {
  const HillsTerrain terrain(hills(15.0, 5));
  int checked = 0;
  for (double y = -9.7; y < 10.0; y += 0.61) {
    for (double x = -9.9; x < 10.0; x += 0.53) {
      double hx, hy;
      fd_slope(terrain, x, y, hx, hy);
      const double len = std::sqrt(1.0 + hx * hx + hy * hy);
      const geometry::Vec3 n = terrain.normal(x, y);
      EXPECT_NEAR(norm(n), 1.0, 1e-12);
      EXPECT_NEAR(n.x, -hx / len, 1e-7) << x << ", " << y;
      EXPECT_NEAR(n.y, -hy / len, 1e-7) << x << ", " << y;
      EXPECT_NEAR(n.z, 1.0 / len, 1e-7) << x << ", " << y;
      checked += std::abs(n.z - 1.0) > 1e-4 ? 1 : 0;
    }
  }
  EXPECT_GT(checked, 200) << "most sample points are on a slope";
}

TEST(Terrain, HillsAreFlatOutsideTheirSquare) {
  const HillsTerrain terrain(hills(10.0, 3));
  for (const double x : {-10.01, 10.01, -30.0, 55.0}) {
    EXPECT_EQ(terrain.height(x, 0.3), 0.0);
    EXPECT_EQ(terrain.height(0.3, x), 0.0);
    EXPECT_EQ(terrain.normal(x, x).z, 1.0);
  }
  // Continuous at the edge: every hill lies inside.
  EXPECT_NEAR(terrain.height(9.999, 2.0), 0.0, 1e-9);
}

TEST(Terrain, SameSeedSameHillsOtherSeedOtherHills) {
  const HillsTerrain a(hills(10.0, 3)), b(hills(10.0, 3)), c(hills(10.0, 4));
  double largest_difference = 0.0;
  for (double y = -10.0; y <= 10.0; y += 0.25) {
    for (double x = -10.0; x <= 10.0; x += 0.25) {
      ASSERT_EQ(a.height(x, y), b.height(x, y));
      largest_difference = std::max(largest_difference, std::abs(a.height(x, y) - c.height(x, y)));
    }
  }
  EXPECT_GT(largest_difference, 0.05);
  // A zero grade is flat.
  EXPECT_EQ(HillsTerrain(hills(0.0, 3)).height(1.0, 1.0), 0.0);
}

TEST(Terrain, RejectsImpossibleHills) {
  EXPECT_THROW(HillsTerrain(hills(10.0, 1, 5.0, 3.0)), std::invalid_argument);
  EXPECT_THROW(HillsTerrain(hills(95.0, 1)), std::invalid_argument);
}

TEST(Terrain, ObstaclesRaiseTheGroundOverTheirFootprints) {
  const CompositeTerrain terrain(
      std::make_shared<FlatTerrain>(),
      {Obstacle::box(2.0, 0.0, 2.0, 1.0, 0.3), Obstacle::box(-3.0, 0.0, 2.0, 0.2, 0.5, 45 * kDeg),
       Obstacle::cylinder(0.0, 3.0, 0.5, 0.8)});
  // Box: |x - 2| <= 1, |y| <= 0.5.
  EXPECT_DOUBLE_EQ(terrain.height(2.0, 0.0), 0.3);
  EXPECT_DOUBLE_EQ(terrain.height(2.95, 0.45), 0.3);
  EXPECT_DOUBLE_EQ(terrain.height(3.05, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(terrain.height(2.0, 0.55), 0.0);
  // Turned box: long axis along (1, 1).
  EXPECT_DOUBLE_EQ(terrain.height(-3.0 + 0.6, 0.6), 0.5);
  EXPECT_DOUBLE_EQ(terrain.height(-3.0 + 0.6, -0.6), 0.0);
  EXPECT_DOUBLE_EQ(terrain.height(-3.0 + 0.9, 0.0), 0.0);
  // Cylinder.
  EXPECT_DOUBLE_EQ(terrain.height(0.0, 3.0), 0.8);
  EXPECT_DOUBLE_EQ(terrain.height(0.35, 3.35), 0.8);
  EXPECT_DOUBLE_EQ(terrain.height(0.4, 3.4), 0.0);
  EXPECT_EQ(terrain.normal(2.0, 0.0).z, 1.0);
}

TEST(Terrain, ObstaclesStandOnTheBaseGround) {
  const auto incline = std::make_shared<InclineTerrain>(10.0 * kDeg);
  const CompositeTerrain terrain(incline, {Obstacle::box(2.0, 0.0, 1.0, 1.0, 0.4)});
  const double top = incline->height(2.0, 0.0) + 0.4;
  EXPECT_DOUBLE_EQ(terrain.top(0), top);
  EXPECT_DOUBLE_EQ(terrain.height(2.4, 0.0), top) << "a flat top";
  const geometry::Vec3 up = terrain.normal(2.4, 0.0);
  EXPECT_EQ(up.x, 0.0);
  EXPECT_EQ(up.z, 1.0);
  // Beside the box the incline, with its own normal.
  EXPECT_DOUBLE_EQ(terrain.height(0.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(terrain.normal(0.0, 0.0).x, incline->normal(0.0, 0.0).x);
}

TEST(Terrain, ObstacleContactHasSideWalls) {
  const CompositeTerrain terrain(
      std::make_shared<FlatTerrain>(),
      {Obstacle::box(0.0, 0.0, 2.0, 2.0, 0.5, 30 * kDeg), Obstacle::cylinder(5.0, 0.0, 1.0, 0.5)});
  const double r = 0.02;
  // Resting on the top: the height-field rule.
  SurfaceContact c = terrain.contact({0.2, 0.1, 0.5 + 0.015}, r);
  EXPECT_NEAR(c.depth, 0.005, 1e-12);
  EXPECT_NEAR(c.normal.z, 1.0, 1e-12);
  // Pressed against a wall of the turned box, halfway up: pushed out along
  // the wall's normal (cos 30, sin 30, 0).
  const double out = 1.0 + 0.01;
  c = terrain.contact({out * std::cos(30 * kDeg), out * std::sin(30 * kDeg), 0.25}, r);
  EXPECT_NEAR(c.depth, 0.01, 1e-12);
  EXPECT_NEAR(c.normal.x, std::cos(30 * kDeg), 1e-12);
  EXPECT_NEAR(c.normal.y, std::sin(30 * kDeg), 1e-12);
  EXPECT_NEAR(c.normal.z, 0.0, 1e-12);
  // Slightly inside the cylinder's wall: pushed back out radially.
  c = terrain.contact({5.0, -0.995, 0.1}, r);
  EXPECT_NEAR(c.depth, r + 0.005, 1e-12);
  EXPECT_NEAR(c.normal.y, -1.0, 1e-12);
  // Over the cylinder's rim edge: the normal points from the edge.
  c = terrain.contact({6.01, 0.0, 0.51}, r);
  EXPECT_NEAR(c.depth, r - 0.01 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(c.normal.x, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(c.normal.z, std::sqrt(0.5), 1e-12);
  // Far from any obstacle: the ground.
  c = terrain.contact({3.0, 3.0, 0.01}, r);
  EXPECT_NEAR(c.depth, 0.01, 1e-12);
  EXPECT_EQ(c.normal.z, 1.0);
  // The default contact of a plain height field is the world's rule.
  const HillsTerrain hilly(hills(12.0, 2));
  const geometry::Vec3 p{1.3, -2.1, hilly.height(1.3, -2.1) + 0.01};
  c = hilly.contact(p, r);
  EXPECT_NEAR(c.depth, r - 0.01 * hilly.normal(p.x, p.y).z, 1e-12);
}

// ---------------------------------------------------------------- world file

WorldSpec parse(const std::string& text) {
  return parse_world(config::YamlField::load_string(text, "w.yaml"));
}

// The message of the ConfigError that parsing `text` throws.
std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const config::ConfigError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(Terrain, WorldFileReadsHillsAndObstacles) {
  const WorldSpec spec = parse(R"(
terrain: {type: hills, max_grade_deg: 12, seed: 3, extent_m: 16, hill_radius_m: 2}
obstacles:
  - box: {centre_m: [4, 5], size_m: [2, 1, 0.4], yaw_deg: 90}
  - cylinder: {centre_m: [-20, 0], radius_m: 0.5, height_m: 0.3}
robots: [{model: superball}]
)");
  const auto* composite = dynamic_cast<const CompositeTerrain*>(spec.terrain.get());
  ASSERT_NE(composite, nullptr);
  const auto* base = dynamic_cast<const HillsTerrain*>(&composite->base());
  ASSERT_NE(base, nullptr);
  EXPECT_NEAR(base->spec().max_grade_rad, 12 * kDeg, 1e-15);
  EXPECT_EQ(base->spec().seed, 3u);
  EXPECT_EQ(base->spec().extent_m, 16.0);
  EXPECT_EQ(base->spec().hill_radius_m, 2.0);
  ASSERT_EQ(composite->obstacles().size(), 2u);
  const Obstacle& box = composite->obstacles()[0];
  EXPECT_EQ(box.shape, Obstacle::Shape::box);
  EXPECT_EQ(box.size_y_m, 1.0);
  EXPECT_NEAR(box.yaw_rad, M_PI / 2, 1e-15);
  // Turned 90 degrees: 1 m along x, 2 m along y.
  EXPECT_NEAR(spec.terrain->height(4.0, 5.9), base->height(4.0, 5.0) + 0.4, 1e-12);
  EXPECT_NEAR(spec.terrain->height(4.6, 5.0), base->height(4.6, 5.0), 1e-12);
  EXPECT_DOUBLE_EQ(spec.terrain->height(-20.0, 0.0), 0.3) << "outside the hills, on z = 0";

  // Defaults: seed 1, 20 m, 3 m hills; an empty obstacle list adds nothing.
  const WorldSpec plain = parse(
      "terrain: {type: hills, max_grade_deg: 8}\nobstacles: []\n"
      "robots: [{}]\n");
  const auto* defaults = dynamic_cast<const HillsTerrain*>(plain.terrain.get());
  ASSERT_NE(defaults, nullptr);
  EXPECT_EQ(defaults->spec().seed, 1u);
  EXPECT_EQ(defaults->spec().extent_m, 20.0);
  EXPECT_EQ(defaults->spec().hill_radius_m, 3.0);
  // Obstacles on the default flat ground.
  const WorldSpec flat = parse(
      "obstacles: [{cylinder: {centre_m: [0, 0], radius_m: 1, "
      "height_m: 0.2}}]\nrobots: [{}]\n");
  EXPECT_DOUBLE_EQ(flat.terrain->height(0.5, 0.5), 0.2);
}

TEST(Terrain, WorldFileErrorsNameFileLineAndField) {
  struct Case {
    const char* text;
    const char* expected;  // substrings of the message
    const char* field;
  };
  const Case cases[] = {
      {"robots: [{}]\nterrain: {type: hills, angle_deg: 5, max_grade_deg: 3}\n", "unknown field",
       "terrain.angle_deg"},
      {"robots: [{}]\nterrain: {type: hills}\n", "missing 'max_grade_deg:'", "terrain"},
      {"robots: [{}]\nterrain: {type: hills, max_grade_deg: 75}\n", "must lie in [0, 60]",
       "terrain.max_grade_deg"},
      {"robots: [{}]\nterrain: {type: hills, max_grade_deg: 5, seed: -2}\n", "negative",
       "terrain.seed"},
      {"robots: [{}]\nterrain: {type: hills, max_grade_deg: 5, extent_m: 4}\n", "2.5 to 100",
       "terrain.extent_m"},
      {"robots: [{}]\nterrain: {type: bumpy}\n", "expected flat, incline or hills", "terrain.type"},
      {"robots: [{}]\nterrain: {type: flat, angle_deg: 3}\n", "unknown field", "terrain.angle_deg"},
      {"robots: [{}]\nobstacles: {box: {}}\n", "expected a list", "obstacles"},
      {"robots: [{}]\nobstacles:\n  - sphere: {radius_m: 1}\n", "unknown field",
       "obstacles[0].sphere"},
      {"robots: [{}]\nobstacles:\n  - {}\n", "exactly one of box: or cylinder:", "obstacles[0]"},
      {"robots: [{}]\nobstacles:\n  - box: {centre_m: [0, 0], size_m: [1, 1, 1]}\n"
       "    cylinder: {centre_m: [0, 0], radius_m: 1, height_m: 1}\n",
       "exactly one of", "obstacles[0]"},
      {"robots: [{}]\nobstacles:\n  - box: {centre_m: [0, 0], size_m: [1, 1]}\n",
       "expected [sx, sy, sz]", "obstacles[0].box.size_m"},
      {"robots: [{}]\nobstacles:\n  - box: {centre_m: [0, 0], size_m: [1, -1, 1]}\n",
       "each size must lie", "obstacles[0].box.size_m"},
      {"robots: [{}]\nobstacles:\n  - box: {size_m: [1, 1, 1]}\n", "missing 'centre_m",
       "obstacles[0].box"},
      {"robots: [{}]\nobstacles:\n  - box: {centre_m: [0, 0], size_m: [1, 1, 1], height_m: 2}\n",
       "unknown field", "obstacles[0].box.height_m"},
      {"robots: [{}]\nobstacles:\n  - cylinder: {centre_m: [0, 0, 0], radius_m: 1, height_m: 1}\n",
       "expected [x, y]", "obstacles[0].cylinder.centre_m"},
      {"robots: [{}]\nobstacles:\n  - cylinder: {centre_m: [0, 0], radius_m: 0, height_m: 1}\n",
       "must lie in", "obstacles[0].cylinder.radius_m"},
      {"robots: [{}]\nobstacles:\n  - cylinder: {centre_m: [0, 0], radius_m: 1}\n",
       "missing 'height_m:'", "obstacles[0].cylinder"},
  };
  for (const Case& c : cases) {
    const std::string message = error_of(c.text);
    EXPECT_NE(message.find(c.expected), std::string::npos) << c.text << "\n -> " << message;
    EXPECT_NE(message.find(std::string("'") + c.field + "'"), std::string::npos)
        << c.text << "\n -> " << message;
    // Each of these problems sits on line 2 or later of its file.
    EXPECT_TRUE(message.rfind("w.yaml:2:", 0) == 0 || message.rfind("w.yaml:3:", 0) == 0 ||
                message.rfind("w.yaml:4:", 0) == 0)
        << c.text << "\n -> " << message;
  }
}

// ---------------------------------------------------------------- physics

TEST(Terrain, RobotComesToRestOnABoxTop) {
  constexpr double kBoxHeight = 0.3;
  const auto terrain = std::make_shared<CompositeTerrain>(
      std::make_shared<FlatTerrain>(),
      std::vector<Obstacle>{Obstacle::box(0.0, 0.0, 3.0, 3.0, kBoxHeight)});
  // Damped muscles (as in the World settling test): undamped, the shape rings.
  model::TensegrityModel model = testing::superball(100.0);
  const double radius = model.rods[0].radius_m;
  WorldSpec spec;
  spec.terrain = terrain;
  const auto orientation = face_down_orientation(model, 0);
  spec.robots.push_back(RobotPlacement{
      std::move(model), geometry::Vec3{0.0, 0.0, 0.7 + terrain->height(0.0, 0.0)}, orientation});
  World world(std::move(spec));
  world.advance(4.0);
  const RobotReading r = world.read(0);
  EXPECT_EQ(testing::contact_count(r), 3) << "resting on a face";
  for (std::size_t n = 0; n < r.nodes_m.size(); ++n) {
    if (!r.node_in_contact[n]) {
      EXPECT_GT(r.nodes_m[n].z, kBoxHeight + radius) << "node " << n;
      continue;
    }
    // On the top, compressed by about its share of the weight / 1e5 N/m.
    EXPECT_NEAR(r.nodes_m[n].z, kBoxHeight + radius, 0.003) << "node " << n;
    EXPECT_LT(std::max(std::abs(r.nodes_m[n].x), std::abs(r.nodes_m[n].y)), 1.5) << "node " << n;
  }
  EXPECT_LT(std::hypot(r.velocity_m_s.x, r.velocity_m_s.y, r.velocity_m_s.z), 0.05);
}

TEST(Terrain, RobotOnHillsTouchesTheSurface) {
  const auto terrain = std::make_shared<HillsTerrain>(hills(8.0, 3));
  model::TensegrityModel model = testing::superball(100.0);
  const double radius = model.rods[0].radius_m;
  WorldSpec spec;
  spec.terrain = terrain;
  const auto orientation = face_down_orientation(model, 0);
  spec.robots.push_back(RobotPlacement{
      std::move(model), geometry::Vec3{1.0, -2.0, 0.7 + terrain->height(1.0, -2.0)}, orientation});
  World world(std::move(spec));
  world.advance(3.0);
  const RobotReading r = world.read(0);
  EXPECT_GE(testing::contact_count(r), 3);
  for (std::size_t n = 0; n < r.nodes_m.size(); ++n) {
    const geometry::Vec3& p = r.nodes_m[n];
    ASSERT_TRUE(std::isfinite(p.z));
    const double clearance = (p.z - terrain->height(p.x, p.y)) * terrain->normal(p.x, p.y).z;
    if (r.node_in_contact[n]) {
      EXPECT_NEAR(clearance, radius, 0.003) << "node " << n;
    } else {
      EXPECT_GT(clearance, radius) << "node " << n;
    }
  }
}

}  // namespace
}  // namespace icosa::sim::world
