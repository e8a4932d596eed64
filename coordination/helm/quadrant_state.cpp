#include "coordination/helm/quadrant_state.hpp"

#include <algorithm>
#include <cmath>

namespace icosa::coordination::helm {

namespace {

// Quadrant in the robot's frame from precomputed cos/sin of the heading.
inline int quadrant_index(double c, double s, double dx, double dy) {
  const double forward = dx * c + dy * s;
  const double left = -dx * s + dy * c;
  if (std::abs(forward) >= std::abs(left)) return forward >= 0.0 ? kFront : kBack;
  return left > 0.0 ? kLeft : kRight;
}

}  // namespace

Quadrant quadrant_of(double heading_rad, double dx, double dy) {
  return static_cast<Quadrant>(
      quadrant_index(std::cos(heading_rad), std::sin(heading_rad), dx, dy));
}

QuadrantState quadrant_state(const QuadrantStateSpec& spec,
                             std::span<const sim::abstract::AbstractRobot> robots,
                             std::span<const domains::Poi> pois, std::size_t agent) {
  const sim::abstract::AbstractRobot& me = robots[agent];
  const double c = std::cos(me.heading_rad);
  const double s = std::sin(me.heading_rad);
  const double min2 = spec.min_distance * spec.min_distance;
  std::array<double, 8> sums{};
  for (const domains::Poi& poi : pois) {
    const double dx = poi.position.x - me.x_m;
    const double dy = poi.position.y - me.y_m;
    const double d = std::sqrt(std::max(dx * dx + dy * dy, min2));
    sums[static_cast<std::size_t>(quadrant_index(c, s, dx, dy))] += poi.value / d;
  }
  for (std::size_t j = 0; j < robots.size(); ++j) {
    if (j == agent) continue;
    const double dx = robots[j].x_m - me.x_m;
    const double dy = robots[j].y_m - me.y_m;
    const double d = std::sqrt(std::max(dx * dx + dy * dy, min2));
    sums[4 + static_cast<std::size_t>(quadrant_index(c, s, dx, dy))] += 1.0 / d;
  }
  QuadrantState state;
  for (std::size_t q = 0; q < 4; ++q) {
    state[q] = sums[q] / (sums[q] + spec.poi_scale);
    state[4 + q] = sums[4 + q] / (sums[4 + q] + spec.robot_scale);
  }
  return state;
}

learners::TileCoder quadrant_tile_coder(int tiles, int tilings) {
  return learners::TileCoder(
      std::vector<learners::TileVariable>(8, learners::TileVariable{0.0, 1.0}), tiles, tilings,
      learners::TilingMode::per_variable);
}

}  // namespace icosa::coordination::helm
