#include "sim/world/world_file.hpp"

#include "sim/world/placement.hpp"

#include <array>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace icosa::sim::world {

model::TensegrityModel load_model_by_name(const std::string& name_or_path) {
  const bool is_path = name_or_path.find('/') != std::string::npos ||
                       std::filesystem::path(name_or_path).extension() == ".yaml";
  return is_path ? model::load_model(name_or_path) : model::load_model_preset(name_or_path);
}

WorldSpec load_world(const std::filesystem::path& file) {
  return parse_world(config::YamlField::load_file(file));
}

namespace {

constexpr double kDegree = M_PI / 180.0;

// A number under `parent.key` within [min, max]; `fallback` when absent, or
// a failure naming the parent when absent and required (no fallback).
double number_in(const config::YamlField& parent, const char* key, double min, double max,
                 const double* fallback = nullptr) {
  const config::YamlField field = parent.child(key);
  if (!field.defined()) {
    if (fallback == nullptr) parent.fail(std::string("missing '") + key + ":'");
    return *fallback;
  }
  const double value = field.as<double>();
  if (!(value >= min && value <= max)) {
    std::ostringstream range;
    range << "must lie in [" << min << ", " << max << "], got " << value;
    field.fail(range.str());
  }
  return value;
}

double number_in(const config::YamlField& parent, const char* key, double min, double max,
                 double fallback) {
  return number_in(parent, key, min, max, &fallback);
}

std::vector<double> numbers(const config::YamlField& field, std::size_t count, const char* shape) {
  const auto values = field.as<std::vector<double>>();
  if (values.size() != count) field.fail(std::string("expected ") + shape);
  for (const double v : values) {
    if (!std::isfinite(v)) field.fail(std::string("expected finite numbers ") + shape);
  }
  return values;
}

//   - box: {centre_m: [x, y], size_m: [sx, sy, sz], yaw_deg: 0}
//   - cylinder: {centre_m: [x, y], radius_m: r, height_m: h}
Obstacle parse_obstacle(const config::YamlField& entry) {
  entry.expect_keys({"box", "cylinder"});
  const config::YamlField box = entry.child("box");
  const config::YamlField cylinder = entry.child("cylinder");
  if (box.defined() == cylinder.defined()) entry.fail("expected exactly one of box: or cylinder:");
  const config::YamlField& shape = box.defined() ? box : cylinder;
  if (box.defined()) {
    box.expect_keys({"centre_m", "size_m", "yaw_deg"});
  } else {
    cylinder.expect_keys({"centre_m", "radius_m", "height_m"});
  }
  const config::YamlField centre_field = shape.child("centre_m");
  if (!centre_field.defined()) shape.fail("missing 'centre_m: [x, y]'");
  const std::vector<double> centre = numbers(centre_field, 2, "[x, y]");
  if (cylinder.defined()) {
    return Obstacle::cylinder(centre[0], centre[1], number_in(cylinder, "radius_m", 1e-3, 1000.0),
                              number_in(cylinder, "height_m", 1e-3, 1000.0));
  }
  const config::YamlField size_field = box.child("size_m");
  if (!size_field.defined()) box.fail("missing 'size_m: [sx, sy, sz]'");
  const std::vector<double> size = numbers(size_field, 3, "[sx, sy, sz]");
  for (const double s : size) {
    if (!(s >= 1e-3 && s <= 1000.0)) size_field.fail("each size must lie in [0.001, 1000] m");
  }
  const double yaw = number_in(box, "yaw_deg", -360.0, 360.0, 0.0);
  return Obstacle::box(centre[0], centre[1], size[0], size[1], size[2], yaw * kDegree);
}

}  // namespace

std::shared_ptr<const Terrain> parse_terrain(const config::YamlField& terrain) {
  terrain.expect_map();
  const config::YamlField type_field = terrain.child("type");
  const std::string type = type_field.defined() ? type_field.as<std::string>() : "flat";
  if (type == "flat") {
    terrain.expect_keys({"type"});
    return std::make_shared<FlatTerrain>();
  }
  if (type == "incline") {
    terrain.expect_keys({"type", "angle_deg"});
    const double angle = number_in(terrain, "angle_deg", -90.0, 90.0);
    if (std::abs(angle) >= 60.0) terrain.child("angle_deg").fail("must be within +-60 degrees");
    return std::make_shared<InclineTerrain>(angle * kDegree);
  }
  if (type == "hills") {
    terrain.expect_keys({"type", "max_grade_deg", "seed", "extent_m", "hill_radius_m"});
    HillsSpec hills;
    hills.max_grade_rad = number_in(terrain, "max_grade_deg", 0.0, 60.0) * kDegree;
    hills.extent_m = number_in(terrain, "extent_m", 1.0, 1000.0, hills.extent_m);
    hills.hill_radius_m = number_in(terrain, "hill_radius_m", 0.1, 100.0, hills.hill_radius_m);
    const double ratio = hills.extent_m / hills.hill_radius_m;
    if (ratio < 2.5 || ratio > 100.0) {
      (terrain.child("extent_m").defined() ? terrain.child("extent_m") : terrain)
          .fail(
              "extent_m must be 2.5 to 100 times hill_radius_m (a hill must fit; the grade "
              "search grows with the square of the ratio)");
    }
    if (const auto seed = terrain.child("seed"); seed.defined()) {
      const auto value = seed.as<std::int64_t>();
      if (value < 0) seed.fail("must not be negative");
      hills.seed = static_cast<std::uint64_t>(value);
    }
    return std::make_shared<HillsTerrain>(hills);
  }
  type_field.fail("unknown terrain '" + type + "' (expected flat, incline or hills)");
}

namespace {

// The world-wide settings: step, noise, motor speed, threads, gravity, seed.
void parse_settings(const config::YamlField& root, WorldSpec& spec) {
  spec.step_s = number_in(root, "step_s", 1e-6, 0.1, 0.001);
  // 0-300 %: the range of the dissertation's noise experiments (5.3.5).
  spec.actuation_noise_percent = number_in(root, "actuation_noise_percent", 0.0, 300.0, 0.0);
  spec.motor_speed_factor = number_in(root, "motor_speed_factor", 1e-6, 100.0, 1.0);
  spec.threads = static_cast<unsigned>(number_in(root, "threads", 0.0, 256.0, 1.0));
  if (const auto field = root.child("gravity"); field.defined()) spec.gravity = field.as<bool>();
  if (const auto field = root.child("seed"); field.defined()) {
    spec.seed = static_cast<std::uint64_t>(field.as<std::int64_t>());
  }
}

// `obstacles:` on the terrain parsed so far (none: the terrain as it is).
std::shared_ptr<const Terrain> with_obstacles(std::shared_ptr<const Terrain> terrain,
                                              const config::YamlField& obstacles) {
  obstacles.expect_sequence();
  std::vector<Obstacle> parsed;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    parsed.push_back(parse_obstacle(obstacles.item(i)));
  }
  if (parsed.empty()) return terrain;
  return std::make_shared<CompositeTerrain>(std::move(terrain), std::move(parsed));
}

// face: the hull face turned down (an index, or `equilateral` for the first
// equilateral face, where learners start), then yaw_deg about the vertical, then tilted
// onto the terrain under position_m so the face lies against a slope; without a face the
// model frame as given, turned by yaw_deg.
std::array<double, 4> parse_orientation(const config::YamlField& entry,
                                        const model::TensegrityModel& model,
                                        const geometry::Vec3& ground_up) {
  const auto yaw = entry.child("yaw_deg");
  const auto face = entry.child("face");
  if (!face.defined()) {
    if (!yaw.defined()) return {1.0, 0.0, 0.0, 0.0};
    const double half = yaw.as<double>() * M_PI / 360.0;
    return {std::cos(half), 0.0, 0.0, std::sin(half)};
  }
  const std::size_t count = model.hull_faces.size();
  std::size_t index = 0;
  if (face.as<std::string>() == "equilateral") {
    index = first_equilateral_face(model);
  } else {
    const auto number = face.as<std::int64_t>();
    if (number < 0 || static_cast<std::size_t>(number) >= count) {
      face.fail("face must be equilateral or 0-" + std::to_string(count - 1));
    }
    index = static_cast<std::size_t>(number);
  }
  const std::array<double, 4> down = face_down_orientation(model, index);
  return onto_ground(yaw.defined() ? with_yaw(down, yaw.as<double>() * M_PI / 180.0) : down,
                     ground_up);
}

RobotPlacement parse_robot(const config::YamlField& entry, const Terrain& terrain) {
  entry.expect_keys({"model", "position_m", "face", "yaw_deg", "model_overrides"});
  RobotPlacement placement;
  const config::YamlField model = entry.child("model");
  try {
    placement.model = load_model_by_name(model.defined() ? model.as<std::string>() : "superball");
  } catch (const config::ConfigError& error) {
    model.fail(error.what());
  }
  if (const auto overrides = entry.child("model_overrides"); overrides.defined()) {
    apply_overrides(placement.model, overrides);
  }
  if (const auto position = entry.child("position_m"); position.defined()) {
    const auto xyz = position.as<std::vector<double>>();
    if (xyz.size() != 3) position.fail("expected [x, y, z]");
    placement.position_m = {xyz[0], xyz[1], xyz[2]};
  }
  placement.orientation = parse_orientation(
      entry, placement.model, terrain.normal(placement.position_m.x, placement.position_m.y));
  return placement;
}

}  // namespace

WorldSpec parse_world(const config::YamlField& root) {
  root.expect_keys({"step_s", "gravity", "seed", "actuation_noise_percent", "motor_speed_factor",
                    "threads", "terrain", "obstacles", "robots", "sensors"});
  // `sensors:` is sim/sensors' to read (load_sensor_spec): the world does not depend on it.
  WorldSpec spec;
  parse_settings(root, spec);
  if (const auto terrain = root.child("terrain"); terrain.defined()) {
    spec.terrain = parse_terrain(terrain);
  }
  if (const auto obstacles = root.child("obstacles"); obstacles.defined()) {
    spec.terrain = with_obstacles(spec.terrain, obstacles);
  }
  const config::YamlField robots = root.child("robots");
  if (!robots.defined()) root.fail("missing 'robots:' list");
  robots.expect_sequence();
  for (std::size_t i = 0; i < robots.size(); ++i)
    spec.robots.push_back(parse_robot(robots.item(i), *spec.terrain));
  if (spec.robots.empty()) robots.fail("a world needs at least one robot");
  return spec;
}

std::vector<Obstacle> world_obstacles(const WorldSpec& spec) {
  const auto* composite = dynamic_cast<const CompositeTerrain*>(spec.terrain.get());
  return composite == nullptr ? std::vector<Obstacle>{} : composite->obstacles();
}

}  // namespace icosa::sim::world
