#include "components/world/world_map_sample.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/world/terrain.hpp"
#include "sim/world/world_file.hpp"
#include "sim/world/world_spec.hpp"

namespace icosa::components::world {
namespace {

constexpr double kMarginM = 10.0;        // terrain shown around robots and obstacles
constexpr double kFinestSpacingM = 0.5;  // hills vary over metres
constexpr int kMaxNodesPerSide = 200;    // keeps the sample well under its bound

struct Extent {
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
  double max_x = -min_x, max_y = -min_x;
  void add(double x, double y, double reach) {
    min_x = std::min(min_x, x - reach);
    min_y = std::min(min_y, y - reach);
    max_x = std::max(max_x, x + reach);
    max_y = std::max(max_y, y + reach);
  }
};

const sim::world::Terrain& base_terrain(const sim::world::WorldSpec& spec) {
  const auto* composite = dynamic_cast<const sim::world::CompositeTerrain*>(spec.terrain.get());
  return composite == nullptr ? *spec.terrain : composite->base();
}

void add_terrain_grid(msg::WorldMap& map, const sim::world::WorldSpec& spec,
                      const std::vector<sim::world::Obstacle>& obstacles) {
  Extent extent;
  for (const auto& robot : spec.robots) extent.add(robot.position_m.x, robot.position_m.y, 0.0);
  for (const auto& obstacle : obstacles) {
    extent.add(obstacle.x_m, obstacle.y_m,
               std::max({obstacle.size_x_m, obstacle.size_y_m, 2.0 * obstacle.radius_m}));
  }
  if (!std::isfinite(extent.min_x)) extent.add(0.0, 0.0, 0.0);
  extent.add(extent.min_x, extent.min_y, kMarginM);
  extent.add(extent.max_x, extent.max_y, kMarginM);
  const double side = std::max(extent.max_x - extent.min_x, extent.max_y - extent.min_y);
  const double spacing = std::max(kFinestSpacingM, side / (kMaxNodesPerSide - 1));
  const auto columns =
      static_cast<std::uint16_t>(std::ceil((extent.max_x - extent.min_x) / spacing) + 1);
  const auto rows =
      static_cast<std::uint16_t>(std::ceil((extent.max_y - extent.min_y) / spacing) + 1);
  map.origin_x_m(extent.min_x);
  map.origin_y_m(extent.min_y);
  map.spacing_m(spacing);
  map.columns(columns);
  map.rows(rows);
  const sim::world::Terrain& terrain = base_terrain(spec);
  map.heights_m().reserve(static_cast<std::size_t>(columns) * rows);
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < columns; ++i) {
      map.heights_m().push_back(static_cast<float>(
          terrain.height(extent.min_x + i * spacing, extent.min_y + j * spacing)));
    }
  }
}

msg::MapObstacle map_obstacle(const sim::world::Obstacle& obstacle, const sim::world::Terrain& base,
                              double top_z) {
  msg::MapObstacle out;
  out.shape(obstacle.shape == sim::world::Obstacle::Shape::box ? 0 : 1);
  out.x_m(obstacle.x_m);
  out.y_m(obstacle.y_m);
  out.size_x_m(obstacle.size_x_m);
  out.size_y_m(obstacle.size_y_m);
  out.yaw_rad(obstacle.yaw_rad);
  out.radius_m(obstacle.radius_m);
  out.ground_z_m(base.height(obstacle.x_m, obstacle.y_m));
  out.top_z_m(top_z);
  return out;
}

msg::RobotStructure robot_structure(const sim::model::TensegrityModel& model,
                                    std::uint32_t robot_id) {
  msg::RobotStructure out;
  out.robot_id(robot_id);
  for (std::size_t r = 0; r < model.rods.size() && r < 6; ++r) {
    out.rod_ends()[2 * r] = static_cast<std::uint8_t>(model.rods[r].node_a);
    out.rod_ends()[2 * r + 1] = static_cast<std::uint8_t>(model.rods[r].node_b);
  }
  for (std::size_t c = 0; c < model.muscles.size() && c < 24; ++c) {
    out.cable_ends()[2 * c] = static_cast<std::uint8_t>(model.muscles[c].node_a);
    out.cable_ends()[2 * c + 1] = static_cast<std::uint8_t>(model.muscles[c].node_b);
  }
  out.rod_radius_m(model.rods.empty() ? 0.025 : model.rods.front().radius_m);
  out.tension_limit_n(model.motor.tension_limit_n);
  return out;
}

}  // namespace

msg::WorldMap world_map_sample(const std::string& world, const sim::world::WorldSpec& spec,
                               const std::vector<std::uint32_t>& robot_ids) {
  msg::WorldMap map;
  map.world(world);
  const std::vector<sim::world::Obstacle> obstacles = sim::world::world_obstacles(spec);
  add_terrain_grid(map, spec, obstacles);
  const auto* composite = dynamic_cast<const sim::world::CompositeTerrain*>(spec.terrain.get());
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    map.obstacles().push_back(map_obstacle(obstacles[i], base_terrain(spec), composite->top(i)));
  }
  for (std::size_t r = 0; r < spec.robots.size() && r < robot_ids.size(); ++r) {
    map.robots().push_back(robot_structure(spec.robots[r].model, robot_ids[r]));
  }
  return map;
}

}  // namespace icosa::components::world
