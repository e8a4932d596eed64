#include "coordination/helm/task_state.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace icosa::coordination::helm {

RobotFrame robot_frame(const sim::abstract::AbstractRobot& robot) {
  return {robot.x_m, robot.y_m, std::cos(robot.heading_rad), std::sin(robot.heading_rad)};
}

TaskState task_state(const TaskStateSpec& spec, const sim::abstract::AbstractRobot& robot,
                     domains::Vec2 poi, int others_near) {
  return task_state(spec, robot_frame(robot), poi, others_near);
}

TaskState task_state(const TaskStateSpec& spec,
                     std::span<const sim::abstract::AbstractRobot> robots,
                     std::span<const domains::Poi> pois, std::size_t agent, std::size_t poi) {
  const domains::Vec2 where = pois[poi].position;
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

learners::TileCoder task_tile_coder(const TaskStateSpec& spec, int tiles, int tilings) {
  return learners::TileCoder(
      {{-std::numbers::pi, std::numbers::pi}, {0.0, 1.0}, {0.0, spec.density_max}}, tiles, tilings,
      learners::TilingMode::joint);
}

}  // namespace icosa::coordination::helm
