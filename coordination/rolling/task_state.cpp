#include "coordination/rolling/task_state.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace icosa::coordination {

RobotFrame robot_frame(const sim::rolling::RollingRobot& robot) {
  return {robot.x_m, robot.y_m, std::cos(robot.heading_rad), std::sin(robot.heading_rad)};
}

TaskState task_state(const TaskStateSpec& spec, const sim::rolling::RollingRobot& robot, Vec2 poi,
                     int others_near) {
  return task_state(spec, robot_frame(robot), poi, others_near);
}

TaskState task_state(const TaskStateSpec& spec, std::span<const sim::rolling::RollingRobot> robots,
                     std::span<const Poi> pois, std::size_t agent, std::size_t poi) {
  const Vec2 where = pois[poi].position;
  const double r2 = spec.density_radius * spec.density_radius;
  int others = 0;
  for (std::size_t j = 0; j < robots.size(); ++j) {
    if (j == agent) continue;
    const double dx = robots[j].x_m - where.x;
    const double dy = robots[j].y_m - where.y;
    others += dx * dx + dy * dy < r2 ? 1 : 0;
  }
  return task_state(spec, robots[agent], where, others);
}

TileCoder task_tile_coder(const TaskStateSpec& spec, int tiles, int tilings) {
  return TileCoder({{-std::numbers::pi, std::numbers::pi}, {0.0, 1.0}, {0.0, spec.density_max}},
                   tiles, tilings, TilingMode::joint);
}

}  // namespace icosa::coordination
