#include "sim/model/tensegrity_model.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <set>
#include <sstream>

namespace icosa::sim::model {
namespace {

const double kCableLength = 1.5 * std::sqrt(6.0) / 4.0;  // 0.9186 m

// A valid icosahedron model, written out from the reference geometry one entry
// per line so that a test can break exactly one entry.
std::string base_yaml() {
  const auto shape = geometry::make_icosahedron(1.5);
  std::ostringstream text;
  text << "name: test\ntopology: icosahedron\nnodes:\n";
  for (const auto& n : shape.nodes) text << "  - [" << n.x << ", " << n.y << ", " << n.z << "]\n";
  text << "rod_defaults: {mass_kg: 3.0, radius_m: 0.02}\nrods:\n";
  for (std::size_t r = 0; r < shape.rods.size(); ++r) {
    text << "  - {name: rod" << r << ", nodes: [" << shape.rods[r].first << ", "
         << shape.rods[r].second << "]}\n";
  }
  text << "muscle_defaults: {stiffness_n_m: 3000, damping_n_s_m: 0, rest_length_m: 0.9}\n"
          "muscles:\n";
  for (std::size_t i = 0; i < shape.cables.size(); ++i) {
    text << "  - {name: m" << i << ", nodes: [" << shape.cables[i].first << ", "
         << shape.cables[i].second << "]}\n";
  }
  text << "motor: {speed_m_s: 0.3, tension_limit_n: 150, min_rest_length_m: 0.5, "
          "max_rest_length_m: 1.1}\n"
          "contact:\n"
          "  stiffness_n_m: 1.0e5\n"
          "  dissipation_s_m: 1.0\n"
          "  static_friction: 1.0\n"
          "  dynamic_friction: 0.8\n"
          "  friction_stiffness_n_m: 1.0e5\n"
          "  friction_damping_n_s_m: 300\n";
  return text.str();
}

// `text` with the first `from` replaced by `to` (a test error when absent).
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) {
    ADD_FAILURE() << "'" << from << "' is not in the test YAML";
    return text;
  }
  return text.replace(at, from.size(), to);
}

// 1-based line of the first line containing `needle`.
int line_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  if (at == std::string::npos) return -1;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

// The message load_model_from_string throws for `text`, or "" when it loads.
std::string error_of(const std::string& text) {
  try {
    load_model_from_string(text, "bad.yaml");
  } catch (const config::ConfigError& error) {
    return error.what();
  }
  return "";
}

// The text fails to load with one message holding every one of `parts`.
void expect_error(const std::string& text, std::initializer_list<std::string> parts) {
  const std::string message = error_of(text);
  ASSERT_FALSE(message.empty()) << "loaded, but should have failed";
  for (const auto& part : parts)
    EXPECT_NE(message.find(part), std::string::npos)
        << "message lacks '" << part << "':\n  " << message;
}

std::string at_line(const std::string& text, const std::string& needle, int below = 0) {
  return "bad.yaml:" + std::to_string(line_of(text, needle) + below) + ":";
}

std::set<std::array<int, 3>> sorted_triples(const std::vector<HullFace>& faces, int edges) {
  std::set<std::array<int, 3>> triples;
  for (const auto& face : faces) {
    if (face.muscle_edges != edges) continue;
    auto nodes = face.nodes;
    std::sort(nodes.begin(), nodes.end());
    triples.insert(nodes);
  }
  return triples;
}

geometry::Vec3 sub(const geometry::Vec3& a, const geometry::Vec3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}

// Every face's right-hand normal points away from the model's centre.
void expect_outward(const TensegrityModel& model) {
  geometry::Vec3 centre;
  for (const auto& p : model.nodes) {
    centre.x += p.x / static_cast<double>(model.nodes.size());
    centre.y += p.y / static_cast<double>(model.nodes.size());
    centre.z += p.z / static_cast<double>(model.nodes.size());
  }
  for (const auto& face : model.hull_faces) {
    const geometry::Vec3 a = model.nodes[face.nodes[0]];
    const geometry::Vec3 u = sub(model.nodes[face.nodes[1]], a);
    const geometry::Vec3 v = sub(model.nodes[face.nodes[2]], a);
    const geometry::Vec3 n{u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
    const geometry::Vec3 out = sub(a, centre);
    EXPECT_GT(n.x * out.x + n.y * out.y + n.z * out.z, 0.0)
        << face.nodes[0] << "-" << face.nodes[1] << "-" << face.nodes[2];
  }
}

// --- presets -------------------------------------------------------------

void expect_reference_icosahedron(const TensegrityModel& model) {
  const auto shape = geometry::make_icosahedron(1.5);
  EXPECT_EQ(model.topology, "icosahedron");
  ASSERT_EQ(model.nodes.size(), 12u);
  for (std::size_t i = 0; i < 12; ++i)
    EXPECT_NEAR(distance(model.nodes[i], shape.nodes[i]), 0, 1e-12);
  ASSERT_EQ(model.rods.size(), 6u);
  for (std::size_t r = 0; r < 6; ++r) {
    EXPECT_EQ(model.rods[r].node_a, shape.rods[r].first);
    EXPECT_EQ(model.rods[r].node_b, shape.rods[r].second);
    EXPECT_NEAR(distance(model.nodes[model.rods[r].node_a], model.nodes[model.rods[r].node_b]), 1.5,
                1e-12);
  }
  ASSERT_EQ(model.muscles.size(), 24u);
  for (std::size_t i = 0; i < 24; ++i) {
    EXPECT_EQ(model.muscles[i].name, "m" + std::to_string(i));
    EXPECT_EQ(model.muscles[i].node_a, shape.cables[i].first);
    EXPECT_EQ(model.muscles[i].node_b, shape.cables[i].second);
    EXPECT_TRUE(model.muscles[i].enabled);
  }
  // 20 hull faces: FACTS.md's 8 equilateral cable triangles and 12 isosceles
  // faces whose third edge is the 0.75 m gap between two parallel rods' ends.
  ASSERT_EQ(model.hull_faces.size(), 20u);
  const std::set<std::array<int, 3>> facts{{0, 6, 11}, {0, 7, 9}, {1, 4, 11}, {1, 5, 9},
                                           {2, 6, 10}, {2, 7, 8}, {3, 4, 10}, {3, 5, 8}};
  EXPECT_EQ(sorted_triples(model.hull_faces, 3), facts);
  EXPECT_EQ(sorted_triples(model.hull_faces, 2).size(), 12u);
  for (const auto& face : model.hull_faces) {
    if (face.muscle_edges != 2) continue;
    int gaps = 0;
    for (int e = 0; e < 3; ++e) {
      const double length =
          distance(model.nodes[face.nodes[e]], model.nodes[face.nodes[(e + 1) % 3]]);
      if (std::abs(length - 0.75) < 1e-12) ++gaps;
    }
    EXPECT_EQ(gaps, 1);
  }
  expect_outward(model);
}

TEST(TensegrityModel, SuperballPresetHasChapterFiveNumbers) {
  const auto model = load_model_preset("superball");
  EXPECT_EQ(model.name, "superball");
  EXPECT_NE(model.source_file.find("superball.yaml"), std::string::npos);
  expect_reference_icosahedron(model);
  for (const auto& rod : model.rods) {
    EXPECT_DOUBLE_EQ(rod.mass_kg, 3.0);
    EXPECT_GT(rod.radius_m, 0.0);
    EXPECT_DOUBLE_EQ(rod.tube_mass_fraction, 0.15);  // 7.4
  }
  for (const auto& muscle : model.muscles) {
    EXPECT_DOUBLE_EQ(muscle.stiffness_n_m, 3000.0);
    EXPECT_DOUBLE_EQ(muscle.damping_n_s_m, 8.7);  // 10 % of critical, see the preset
  }
  EXPECT_DOUBLE_EQ(model.motor.speed_m_s, 0.3);
  EXPECT_DOUBLE_EQ(model.motor.tension_limit_n, 150.0);
  EXPECT_DOUBLE_EQ(model.motor.max_rest_length_m, 1.1);
  EXPECT_LT(model.motor.min_rest_length_m, model.muscles[0].rest_length_m);
}

TEST(TensegrityModel, OpenLoopPresetHasChapterFourNumbers) {
  const auto model = load_model_preset("superball-openloop");
  EXPECT_EQ(model.name, "superball-openloop");
  expect_reference_icosahedron(model);
  for (const auto& rod : model.rods) {
    EXPECT_DOUBLE_EQ(rod.mass_kg, 2.0);
    EXPECT_DOUBLE_EQ(rod.tube_mass_fraction, 0.15);
  }
  for (const auto& muscle : model.muscles) EXPECT_DOUBLE_EQ(muscle.damping_n_s_m, 7.1);
  EXPECT_DOUBLE_EQ(model.motor.speed_m_s, 0.2);
  EXPECT_DOUBLE_EQ(model.motor.tension_limit_n, 150.0);
  EXPECT_DOUBLE_EQ(model.motor.min_rest_length_m, 0.7);
  EXPECT_DOUBLE_EQ(model.motor.max_rest_length_m, 1.1);
}

TEST(TensegrityModel, PresetPrestressIsWellBelowTheTensionLimit) {
  for (const std::string name : {"superball", "superball-openloop"}) {
    const auto model = load_model_preset(name);
    for (const auto& muscle : model.muscles) {
      const double tension = muscle.stiffness_n_m * (kCableLength - muscle.rest_length_m);
      EXPECT_GT(tension, 0.2 * model.motor.tension_limit_n) << name << " " << muscle.name;
      EXPECT_LT(tension, 0.5 * model.motor.tension_limit_n) << name << " " << muscle.name;
    }
  }
}

// The presets' damping is 10 % of the critical damping 2 sqrt(k m_red) of one
// cable between two end caps (m_red = m_c / 2, m_c = (1 - f) m / 2), to 0.1 N s/m.
TEST(TensegrityModel, PresetDampingIsATenthOfCritical) {
  for (const std::string name : {"superball", "superball-openloop"}) {
    const auto model = load_model_preset(name);
    const RodSpec& rod = model.rods[0];
    const double cap = (1.0 - rod.tube_mass_fraction) * rod.mass_kg / 2.0;
    for (const auto& muscle : model.muscles) {
      const double critical = 2.0 * std::sqrt(muscle.stiffness_n_m * cap / 2.0);
      EXPECT_NEAR(muscle.damping_n_s_m, 0.1 * critical, 0.05) << name << " " << muscle.name;
    }
  }
}

TEST(TensegrityModel, PresetsComeFromIcosaConfigDir) {
  char pattern[] = "/tmp/icosa_model_XXXXXX";
  ASSERT_NE(mkdtemp(pattern), nullptr);
  const std::filesystem::path dir(pattern);
  std::filesystem::create_directories(dir / "robots");
  std::ofstream(dir / "robots" / "custom.yaml")
      << replaced(base_yaml(), "name: test", "name: custom");
  setenv("ICOSA_CONFIG_DIR", pattern, 1);
  EXPECT_EQ(robots_directory(), dir / "robots");
  EXPECT_EQ(load_model_preset("custom").name, "custom");
  try {
    load_model_preset("superbal");
    ADD_FAILURE() << "an unknown preset loaded";
  } catch (const config::ConfigError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("superbal"), std::string::npos) << message;
    EXPECT_NE(message.find("available: custom"), std::string::npos) << message;
  }
  unsetenv("ICOSA_CONFIG_DIR");
  // Without it: the build tree's share/icosa/config, which mirrors the install layout.
  const std::filesystem::path fallback = robots_directory();
  EXPECT_EQ(fallback.parent_path().parent_path().filename(), "icosa") << fallback;
  EXPECT_TRUE(std::filesystem::is_regular_file(fallback / "superball.yaml")) << fallback;
  std::filesystem::remove_all(dir);
}

TEST(TensegrityModel, ErrorsInAFileNameTheFileAndLine) {
  char pattern[] = "/tmp/icosa_model_XXXXXX";
  ASSERT_NE(mkdtemp(pattern), nullptr);
  const auto file = std::filesystem::path(pattern) / "broken.yaml";
  const std::string text =
      replaced(base_yaml(), "{name: m5, nodes: [1, 5]}", "{name: m5, nodes: [1, 1]}");
  std::ofstream(file) << text;
  try {
    load_model(file);
    ADD_FAILURE() << "a broken file loaded";
  } catch (const config::ConfigError& error) {
    const std::string message = error.what();
    const std::string where =
        file.string() + ":" + std::to_string(line_of(text, "{name: m5,")) + ":";
    EXPECT_EQ(message.rfind(where, 0), 0u) << message;
    EXPECT_NE(message.find("muscles[5] (m5)"), std::string::npos) << message;
  }
  std::filesystem::remove_all(pattern);
  EXPECT_THROW(load_model(file), config::ConfigError);  // missing file
}

// --- validation: one ConfigError naming the file and the entry -------------

TEST(TensegrityModel, ReadsTubeMassFractionFromDefaultsAndEntries) {
  EXPECT_DOUBLE_EQ(load_model_from_string(base_yaml(), "t.yaml").rods[0].tube_mass_fraction, 1.0)
      << "absent: a uniform rod";
  auto text = replaced(base_yaml(), "radius_m: 0.02}", "radius_m: 0.02, tube_mass_fraction: 0.3}");
  text = replaced(text, "{name: rod2, nodes: [4, 5]}",
                  "{name: rod2, nodes: [4, 5], tube_mass_fraction: 0}");
  const auto model = load_model_from_string(text, "t.yaml");
  for (std::size_t r = 0; r < model.rods.size(); ++r) {
    EXPECT_DOUBLE_EQ(model.rods[r].tube_mass_fraction, r == 2 ? 0.0 : 0.3) << r;
  }
}

TEST(TensegrityModel, RejectsTubeMassFractionOutsideZeroToOne) {
  const auto defaults =
      replaced(base_yaml(), "radius_m: 0.02}", "radius_m: 0.02, tube_mass_fraction: 1.5}");
  expect_error(defaults, {at_line(defaults, "rod_defaults"), "rod_defaults.tube_mass_fraction",
                          "rods[0] (rod0)", "tube_mass_fraction must lie in [0, 1], got 1.5"});
  const auto entry = replaced(base_yaml(), "{name: rod4, nodes: [8, 9]}",
                              "{name: rod4, nodes: [8, 9], tube_mass_fraction: -0.1}");
  expect_error(entry, {at_line(entry, "{name: rod4,"), "rods[4].tube_mass_fraction",
                       "rods[4] (rod4)", "got -0.1"});
  expect_error(
      replaced(base_yaml(), "radius_m: 0.02}", "radius_m: 0.02, tube_mass_fraction: .nan}"),
      {"rod_defaults.tube_mass_fraction", "expected a finite number, got '.nan'"});
}

TEST(TensegrityModel, BaseYamlIsValid) {
  const auto model = load_model_from_string(base_yaml(), "good.yaml");
  EXPECT_EQ(model.source_file, "good.yaml");
  EXPECT_EQ(model.hull_faces.size(), 20u);
}

TEST(TensegrityModel, RejectsMissingNodes) {
  const auto muscle =
      replaced(base_yaml(), "{name: m5, nodes: [1, 5]}", "{name: m5, nodes: [1, 12]}");
  expect_error(muscle,
               {at_line(muscle, "{name: m5,"), "muscles[5] (m5)", "node 12 does not exist"});
  const auto rod =
      replaced(base_yaml(), "{name: rod2, nodes: [4, 5]}", "{name: rod2, nodes: [-1, 5]}");
  expect_error(rod, {at_line(rod, "{name: rod2,"), "rods[2] (rod2)", "node -1 does not exist"});
}

TEST(TensegrityModel, RejectsSelfLoops) {
  const auto muscle =
      replaced(base_yaml(), "{name: m5, nodes: [1, 5]}", "{name: m5, nodes: [5, 5]}");
  expect_error(muscle, {at_line(muscle, "{name: m5,"), "muscles[5] (m5)", "node 5 to itself"});
  const auto rod =
      replaced(base_yaml(), "{name: rod0, nodes: [0, 1]}", "{name: rod0, nodes: [0, 0]}");
  expect_error(rod, {at_line(rod, "{name: rod0,"), "rods[0] (rod0)", "node 0 to itself"});
}

TEST(TensegrityModel, RejectsDuplicateMusclesInEitherOrder) {
  // m0 joins 0 and 6; make m7 join 6 and 0.
  const auto text =
      replaced(base_yaml(), "{name: m7, nodes: [1, 11]}", "{name: m7, nodes: [6, 0]}");
  expect_error(text, {at_line(text, "{name: m7,"), "muscles[7] (m7)", "muscles[0] (m0)"});
  const auto same =
      replaced(base_yaml(), "{name: m7, nodes: [1, 11]}", "{name: m7, nodes: [0, 6]}");
  expect_error(same, {"muscles[7] (m7)", "muscles[0] (m0) already does"});
}

TEST(TensegrityModel, RejectsAMuscleAlongARodAndDuplicateNames) {
  const auto along =
      replaced(base_yaml(), "{name: m0, nodes: [0, 6]}", "{name: m0, nodes: [1, 0]}");
  expect_error(along, {"muscles[0] (m0)", "ends of rods[0] (rod0)"});
  const auto named = replaced(base_yaml(), "{name: m9,", "{name: m3,");
  expect_error(named, {at_line(named, "{name: m3, nodes: [2"), "muscles[9] (m3)", "already used"});
}

TEST(TensegrityModel, RejectsNonPositiveRodValues) {
  const auto defaults = replaced(base_yaml(), "{mass_kg: 3.0,", "{mass_kg: 0,");
  expect_error(defaults, {at_line(defaults, "rod_defaults"), "rod_defaults.mass_kg",
                          "rods[0] (rod0)", "mass_kg must be positive, got 0"});
  const auto entry = replaced(base_yaml(), "{name: rod3, nodes: [6, 7]}",
                              "{name: rod3, nodes: [6, 7], mass_kg: -1}");
  expect_error(entry, {at_line(entry, "{name: rod3,"), "rods[3] (rod3)", "got -1"});
  const auto radius = replaced(base_yaml(), "radius_m: 0.02}", "radius_m: 0}");
  expect_error(radius, {"rod_defaults.radius_m", "radius_m must be positive"});
  auto zero_length = replaced(base_yaml(), "  - [0.75, 0, 0.375]\n", "  - [-0.75, 0, 0.375]\n");
  expect_error(zero_length, {"rods[0] (rod0)", "same position"});
}

TEST(TensegrityModel, RejectsBadMuscleValues) {
  const auto stiffness = replaced(base_yaml(), "{name: m9, nodes: [2, 7]}",
                                  "{name: m9, nodes: [2, 7], stiffness_n_m: -5}");
  expect_error(stiffness, {at_line(stiffness, "{name: m9,"), "muscles[9] (m9)",
                           "stiffness_n_m must be positive, got -5"});
  const auto damping = replaced(base_yaml(), "damping_n_s_m: 0,", "damping_n_s_m: -0.1,");
  expect_error(damping, {at_line(damping, "muscle_defaults"), "muscle_defaults.damping_n_s_m",
                         "muscles[0] (m0)", "must be zero or positive"});
  const auto rest = replaced(base_yaml(), "{name: m2, nodes: [0, 9]}",
                             "{name: m2, nodes: [0, 9], rest_length_m: 0}");
  expect_error(rest, {"muscles[2] (m2)", "rest_length_m must be positive"});
  const auto range = replaced(base_yaml(), "{name: m3, nodes: [0, 11]}",
                              "{name: m3, nodes: [0, 11], rest_length_m: 1.5}");
  expect_error(range,
               {at_line(range, "{name: m3,"), "muscles[3] (m3)", "outside the motor's range"});
}

TEST(TensegrityModel, RejectsBadMotorValues) {
  const std::string motor =
      "motor: {speed_m_s: 0.3, tension_limit_n: 150, min_rest_length_m: 0.5, "
      "max_rest_length_m: 1.1}";
  const auto line = at_line(base_yaml(), "motor:");
  expect_error(replaced(base_yaml(), "speed_m_s: 0.3", "speed_m_s: 0"),
               {line, "motor.speed_m_s", "speed_m_s must be positive"});
  expect_error(replaced(base_yaml(), "tension_limit_n: 150", "tension_limit_n: -150"),
               {line, "motor.tension_limit_n", "must be positive"});
  expect_error(replaced(base_yaml(), "min_rest_length_m: 0.5", "min_rest_length_m: 0"),
               {"motor.min_rest_length_m", "must be positive"});
  expect_error(replaced(base_yaml(), "min_rest_length_m: 0.5", "min_rest_length_m: 1.1"),
               {line, "motor.min_rest_length_m", "must be less than max_rest_length_m"});
}

TEST(TensegrityModel, RejectsBadContactValues) {
  const auto base = base_yaml();
  expect_error(
      replaced(base, "  stiffness_n_m: 1.0e5", "  stiffness_n_m: 0"),
      {at_line(base, "  stiffness_n_m: 1.0e5"), "contact.stiffness_n_m", "must be positive"});
  expect_error(replaced(base, "dissipation_s_m: 1.0", "dissipation_s_m: -1"),
               {"contact.dissipation_s_m", "zero or positive"});
  expect_error(replaced(base, "static_friction: 1.0", "static_friction: -0.5"),
               {"contact.static_friction", "zero or positive"});
  expect_error(replaced(base, "dynamic_friction: 0.8", "dynamic_friction: 1.2"),
               {at_line(base, "dynamic_friction"), "contact.dynamic_friction",
                "must not exceed static_friction"});
  expect_error(replaced(base, "friction_stiffness_n_m: 1.0e5", "friction_stiffness_n_m: 0"),
               {"contact.friction_stiffness_n_m", "must be positive"});
  expect_error(replaced(base, "friction_damping_n_s_m: 300", "friction_damping_n_s_m: -1"),
               {"contact.friction_damping_n_s_m", "zero or positive"});
  expect_error(
      replaced(base, "friction_damping_n_s_m: 300",
               "friction_damping_n_s_m: 300\n  friction_at: rolling"),
      {at_line(base, "friction_damping_n_s_m", 1), "friction_at", "must be axis or surface"});
}

TEST(TensegrityModel, FrictionActsOnTheAxisUnlessTheContactSaysSurface) {
  EXPECT_EQ(load_model_preset("superball").contact.friction_at, ContactSpec::FrictionAt::axis);
  const auto surface =
      load_model_from_string(replaced(base_yaml(), "friction_damping_n_s_m: 300",
                                      "friction_damping_n_s_m: 300\n  friction_at: surface"),
                             "surface.yaml");
  EXPECT_EQ(surface.contact.friction_at, ContactSpec::FrictionAt::surface);
}

TEST(TensegrityModel, RejectsUnknownKeys) {
  const auto base = base_yaml();
  const auto top = replaced(base, "muscle_defaults:", "muscle_default:");
  expect_error(top, {at_line(top, "muscle_default:"), "muscle_default", "unknown field"});
  expect_error(
      replaced(base, "{name: rod1, nodes: [2, 3]}", "{name: rod1, nodes: [2, 3], mass: 3}"),
      {"rods[1].mass", "unknown field"});
  expect_error(
      replaced(base, "{name: m4, nodes: [1, 4]}", "{name: m4, nodes: [1, 4], stifness_n_m: 3}"),
      {"muscles[4].stifness_n_m", "unknown field"});
  expect_error(replaced(base, "speed_m_s: 0.3", "speed: 0.3"), {"motor.speed", "unknown field"});
  expect_error(replaced(base, "  static_friction:", "  friction:"),
               {"contact.friction", "unknown field"});
  expect_error(replaced(base, "rod_defaults: {mass_kg: 3.0,", "rod_defaults: {mass_kgs: 3.0,"),
               {"rod_defaults.mass_kgs", "unknown field"});
}

TEST(TensegrityModel, RejectsMalformedEntries) {
  const auto base = base_yaml();
  expect_error(replaced(base, "topology: icosahedron", "topology: icosahedrn"),
               {"unknown topology"});
  expect_error(replaced(base, "mass_kg: 3.0", "mass_kg: heavy"),
               {"rod_defaults.mass_kg", "a number"});
  expect_error(replaced(base, "  - [-0.75, 0, 0.375]\n", "  - [-0.75, 0]\n"),
               {"nodes[0]", "expected a position [x, y, z]"});
  expect_error(replaced(base, "{name: m1, nodes: [0, 7]}", "{name: m1, nodes: [0, 7, 9]}"),
               {"muscles[1].nodes", "two node indices"});
  expect_error(replaced(base, "{name: m1, nodes: [0, 7]}", "{name: m1}"),
               {"muscles[1].nodes", "missing required field"});
  const auto cut = base.substr(0, base.find("muscle_defaults:")) + base.substr(base.find("motor:"));
  expect_error(cut, {"muscles", "missing required field"});
}

// --- validation: the icosahedron ---------------------------------------------

TEST(TensegrityModel, IcosahedronNeedsTwelveNodes) {
  const auto text = replaced(
      replaced(base_yaml(), "rod_defaults:", "  - [2, 0, 0]\n  - [3, 0, 0]\nrod_defaults:"),
      "muscle_defaults:", "  - {name: rod6, nodes: [12, 13]}\nmuscle_defaults:");
  // A block list's own line is that of its first entry (yaml-cpp marks it there).
  expect_error(text, {at_line(text, "nodes:", 1), "field 'nodes'", "exactly 12 nodes, got 14"});
  // The same extra rod is fine without the icosahedron checks.
  const auto generic = replaced(text, "topology: icosahedron", "topology: generic");
  EXPECT_EQ(load_model_from_string(generic, "generic.yaml").rods.size(), 7u);
}

TEST(TensegrityModel, EveryNodeIsTheEndOfExactlyOneRod) {
  const auto twice =
      replaced(base_yaml(), "{name: rod5, nodes: [10, 11]}", "{name: rod5, nodes: [10, 9]}");
  expect_error(twice, {at_line(twice, "{name: rod5,"), "rods[5] (rod5)",
                       "node 9 is already the end of rods[4] (rod4)"});
  const auto spare =
      replaced(replaced(base_yaml(), "rod_defaults:", "  - [2, 0, 0]\nrod_defaults:"),
               "topology: icosahedron", "topology: generic");
  expect_error(spare, {at_line(spare, "  - [2, 0, 0]"), "nodes[12]", "end of no rod"});
}

TEST(TensegrityModel, IcosahedronNeedsTwentyFourMuscles) {
  const auto text = replaced(base_yaml(), "  - {name: m23, nodes: [7, 9]}\n", "");
  expect_error(text, {at_line(text, "muscles:", 1), "exactly 24 muscles, got 23"});
}

TEST(TensegrityModel, IcosahedronNeedsFourMusclesOnEveryNode) {
  // m0 moves from 0-6 to 0-8: node 6 keeps 3 muscles, node 8 gets 5.
  const auto text = replaced(base_yaml(), "{name: m0, nodes: [0, 6]}", "{name: m0, nodes: [0, 8]}");
  expect_error(text,
               {at_line(text, "  - [-0.375, -0.75, 0]"), "nodes[6]", "node 6 is on 3 muscles"});
}

TEST(TensegrityModel, IcosahedronNeedsEightEquilateralFaces) {
  // Rewire m0 (0-6) and m12 (3-4) to 0-4 and 3-6: every node keeps 4 muscles,
  // but the cable triangles 0-6-11 and 3-4-10 are broken.
  const auto text =
      replaced(replaced(base_yaml(), "{name: m0, nodes: [0, 6]}", "{name: m0, nodes: [0, 4]}"),
               "{name: m12, nodes: [3, 4]}", "{name: m12, nodes: [3, 6]}");
  expect_error(
      text, {at_line(text, "muscles:", 1), "field 'muscles'", "have 3 muscle edges", "8 and 12"});
}

TEST(TensegrityModel, IcosahedronNeedsTwentyHullFaces) {
  // Node 0 pulled in towards the centre is no longer on the hull.
  const auto text = replaced(base_yaml(), "  - [-0.75, 0, 0.375]\n", "  - [-0.1, 0, 0.05]\n");
  expect_error(text, {"field 'nodes'", "convex hull", "an icosahedron has 20"});
}

// --- hull faces ---------------------------------------------------------------

TEST(TensegrityModel, HullOfATetrahedronIsOutward) {
  const std::string text =
      "name: tetra\n"
      "nodes: [[1, 1, 1], [-1, -1, 1], [-1, 1, -1], [1, -1, -1]]\n"
      "rods: [{nodes: [0, 1]}, {nodes: [2, 3]}]\n"
      "muscles: [{nodes: [0, 2]}, {nodes: [0, 3]}, {nodes: [1, 2]}, {nodes: [1, 3]}]\n";
  const auto model = load_model_from_string(text, "tetra.yaml");
  EXPECT_EQ(model.topology, "generic");
  EXPECT_EQ(model.rods[1].name, "rod1");
  EXPECT_EQ(model.muscles[3].name, "m3");
  ASSERT_EQ(model.hull_faces.size(), 4u);
  expect_outward(model);
  // Every face of the tetrahedron has one rod edge and two muscle edges.
  for (const auto& face : model.hull_faces) EXPECT_EQ(face.muscle_edges, 2);
  // The first face (lowest node indices) in outward order.
  EXPECT_EQ(model.hull_faces.front().nodes, (std::array<int, 3>{0, 1, 3}));
}

// --- overrides --------------------------------------------------------------

config::YamlField overrides_of(const std::string& text) {
  return config::YamlField::load_string(text, "exp.yaml").child("model_overrides");
}

TEST(TensegrityModel, OverridesChangeMotorContactMusclesAndRods) {
  auto model = load_model_preset("superball");
  apply_overrides(model, overrides_of("model_overrides:\n"
                                      "  motor: {speed_m_s: 0.05, tension_limit_n: 400}\n"
                                      "  contact: {static_friction: 0.5, dynamic_friction: 0.4}\n"
                                      "  muscles: {stiffness_n_m: 1000, rest_length_m: 0.85}\n"
                                      "  rods: {mass_kg: 2.5, tube_mass_fraction: 0.4}\n"));
  EXPECT_DOUBLE_EQ(model.motor.speed_m_s, 0.05);
  EXPECT_DOUBLE_EQ(model.motor.tension_limit_n, 400.0);
  EXPECT_DOUBLE_EQ(model.motor.max_rest_length_m, 1.1);  // untouched
  EXPECT_DOUBLE_EQ(model.contact.static_friction, 0.5);
  EXPECT_DOUBLE_EQ(model.contact.dynamic_friction, 0.4);
  EXPECT_DOUBLE_EQ(model.contact.friction_stiffness_n_m, 1e5);  // untouched
  for (const auto& muscle : model.muscles) {
    EXPECT_DOUBLE_EQ(muscle.stiffness_n_m, 1000.0);
    EXPECT_DOUBLE_EQ(muscle.rest_length_m, 0.85);
    EXPECT_DOUBLE_EQ(muscle.damping_n_s_m, 8.7);  // untouched: the preset's
  }
  for (const auto& rod : model.rods) {
    EXPECT_DOUBLE_EQ(rod.mass_kg, 2.5);
    EXPECT_DOUBLE_EQ(rod.tube_mass_fraction, 0.4);
    EXPECT_DOUBLE_EQ(rod.radius_m, 0.0175);  // untouched
  }
  EXPECT_EQ(model.hull_faces.size(), 20u);
}

TEST(TensegrityModel, OverridesSetEachRestLengthAndDisableMuscles) {
  auto model = load_model_preset("superball");
  std::string lengths;
  for (int i = 0; i < 24; ++i) lengths += (i ? ", " : "") + std::to_string(0.8 + 0.01 * i);
  apply_overrides(model, overrides_of("model_overrides:\n  rest_lengths_m: [" + lengths +
                                      "]\n  disabled_muscles: [3, 7]\n"));
  for (int i = 0; i < 24; ++i) {
    EXPECT_NEAR(model.muscles[i].rest_length_m, 0.8 + 0.01 * i, 1e-9) << i;
    EXPECT_EQ(model.muscles[i].enabled, i != 3 && i != 7) << i;
  }
}

// The override's message names its own file, line and entry; the model keeps
// its earlier values.
void expect_override_error(const std::string& text, std::initializer_list<std::string> parts) {
  auto model = load_model_preset("superball");
  const auto before = model.motor.speed_m_s;
  try {
    apply_overrides(model, overrides_of(text));
    ADD_FAILURE() << "override accepted:\n" << text;
  } catch (const config::ConfigError& error) {
    const std::string message = error.what();
    for (const auto& part : parts)
      EXPECT_NE(message.find(part), std::string::npos)
          << "message lacks '" << part << "':\n  " << message;
  }
  EXPECT_DOUBLE_EQ(model.motor.speed_m_s, before);
  for (const auto& muscle : model.muscles) {
    EXPECT_DOUBLE_EQ(muscle.stiffness_n_m, 3000.0);
    EXPECT_TRUE(muscle.enabled);
  }
}

TEST(TensegrityModel, OverridesRejectUnknownKeys) {
  expect_override_error("model_overrides:\n  motors: {speed_m_s: 0.1}\n",
                        {"exp.yaml:2:", "model_overrides.motors", "unknown field"});
  expect_override_error("model_overrides:\n  motor: {sped_m_s: 0.1}\n",
                        {"exp.yaml:2:", "model_overrides.motor.sped_m_s", "unknown field"});
  expect_override_error("model_overrides:\n  muscles: {enabled: false}\n",
                        {"model_overrides.muscles.enabled", "unknown field"});
  expect_override_error("model_overrides:\n  rods: {name: x}\n", {"model_overrides.rods.name"});
}

TEST(TensegrityModel, OverridesAreValidated) {
  expect_override_error(
      "model_overrides:\n  motor: {speed_m_s: 0.2}\n  muscles: {stiffness_n_m: -1}\n",
      {"exp.yaml:3:", "model_overrides.muscles.stiffness_n_m", "muscles[0] (m0)",
       "must be positive"});
  expect_override_error("model_overrides:\n  contact: {dynamic_friction: 2}\n",
                        {"exp.yaml:2:", "must not exceed static_friction"});
  expect_override_error("model_overrides:\n  rest_lengths_m: [0.9, 0.9]\n",
                        {"exp.yaml:2:", "expected 24 rest lengths"});
  std::string lengths;
  for (int i = 0; i < 24; ++i) lengths += i == 5 ? ", 2.0" : (i ? ", 0.9" : "0.9");
  expect_override_error("model_overrides:\n  rest_lengths_m: [" + lengths + "]\n",
                        {"exp.yaml:2:", "model_overrides.rest_lengths_m[5]", "muscles[5] (m5)",
                         "outside the motor's range"});
  expect_override_error("model_overrides:\n  rods: {tube_mass_fraction: 2}\n",
                        {"exp.yaml:2:", "model_overrides.rods.tube_mass_fraction", "rods[0] (rod0)",
                         "must lie in [0, 1], got 2"});
  expect_override_error("model_overrides:\n  disabled_muscles: [3, 24]\n",
                        {"model_overrides.disabled_muscles[1]", "muscle 24 does not exist"});
  expect_override_error(
      "model_overrides:\n  muscles: {rest_length_m: 0.9}\n  rest_lengths_m: [" + lengths + "]\n",
      {"not both"});
}

TEST(TensegrityModel, NoOverridesChangeNothing) {
  auto model = load_model_preset("superball");
  apply_overrides(model, overrides_of("other: 1\n"));
  EXPECT_DOUBLE_EQ(model.motor.speed_m_s, 0.3);
}

// --- models built in code ----------------------------------------------------

TEST(TensegrityModel, ValidateNamesEntriesOfModelsBuiltInCode) {
  auto model = load_model_preset("superball");
  model.origins.clear();
  model.source_file = "in-code";
  model.muscles[11].node_b = model.muscles[11].node_a;
  try {
    validate(model);
    ADD_FAILURE() << "validated a self-loop";
  } catch (const config::ConfigError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("in-code: field 'muscles[11].nodes'"), std::string::npos) << message;
    EXPECT_NE(message.find("muscles[11] (m11)"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace icosa::sim::model
