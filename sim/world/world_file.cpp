#include "sim/world/world_file.hpp"

#include <cmath>

namespace icosa::sim {

TensegrityModel load_model_by_name(const std::string& name_or_path) {
  const bool is_path = name_or_path.find('/') != std::string::npos ||
                       std::filesystem::path(name_or_path).extension() == ".yaml";
  return is_path ? load_model(name_or_path) : load_model_preset(name_or_path);
}

WorldSpec load_world(const std::filesystem::path& file) {
  return parse_world(config::YamlField::load_file(file));
}

WorldSpec parse_world(const config::YamlField& root) {
  root.expect_keys({"step_s", "gravity", "seed", "actuation_noise_percent", "motor_speed_factor",
                    "terrain", "robots"});
  WorldSpec spec;
  auto number = [&](const char* key, double fallback, double min, double max) {
    const config::YamlField field = root.child(key);
    if (!field.defined()) return fallback;
    const double value = field.as<double>();
    if (value < min || value > max) {
      field.fail("must lie in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    }
    return value;
  };
  spec.step_s = number("step_s", 0.001, 1e-6, 0.1);
  spec.actuation_noise_percent = number("actuation_noise_percent", 0.0, 0.0, 100.0);
  spec.motor_speed_factor = number("motor_speed_factor", 1.0, 1e-6, 100.0);
  if (const auto field = root.child("gravity"); field.defined()) spec.gravity = field.as<bool>();
  if (const auto field = root.child("seed"); field.defined()) {
    spec.seed = static_cast<std::uint64_t>(field.as<std::int64_t>());
  }
  if (const auto terrain = root.child("terrain"); terrain.defined()) {
    terrain.expect_keys({"type", "angle_deg"});
    const std::string type = terrain.child("type").defined()
                                 ? terrain.child("type").as<std::string>()
                                 : std::string("flat");
    if (type == "flat") {
      spec.terrain = std::make_shared<FlatTerrain>();
    } else if (type == "incline") {
      const double angle = terrain.child("angle_deg").as<double>();
      if (std::abs(angle) >= 60.0) terrain.child("angle_deg").fail("must be within +-60 degrees");
      spec.terrain = std::make_shared<InclineTerrain>(angle * M_PI / 180.0);
    } else {
      terrain.child("type").fail("unknown terrain '" + type + "' (expected flat or incline)");
    }
  }
  const config::YamlField robots = root.child("robots");
  if (!robots.defined()) root.fail("missing 'robots:' list");
  robots.expect_sequence();
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const config::YamlField entry = robots.item(i);
    entry.expect_keys({"model", "position_m", "yaw_deg", "model_overrides"});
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
    if (const auto yaw = entry.child("yaw_deg"); yaw.defined()) {
      const double half = yaw.as<double>() * M_PI / 360.0;
      placement.orientation = {std::cos(half), 0.0, 0.0, std::sin(half)};
    }
    spec.robots.push_back(std::move(placement));
  }
  if (spec.robots.empty()) robots.fail("a world needs at least one robot");
  return spec;
}

}  // namespace icosa::sim
