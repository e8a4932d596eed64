#pragma once

// The per-task state of HELM in the rolling-robot POI domain (section 6.2.2, Figure 6.10-b):
// for robot i and POI p (one POI = one task of the low-level MDP M'),
//   angle     the angle from the robot's heading to the direction of p, in [-pi, pi]
//             (positive: p is to the left, counter-clockwise);
//   distance  the distance to p, square-root scaled: sqrt(min(d, distance_max) / distance_max)
//             in [0, 1], so that the 11 tiles are fine near the POI (where the observation
//             is earned) and coarse far away;
//   density   the other robots (not i) strictly within density_radius of p, clamped to
//             density_max.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <span>

#include "coordination/domains/poi_field.hpp"
#include "coordination/learners/tile_coder.hpp"
#include "sim/abstract/abstract_world.hpp"

namespace icosa::coordination::helm {

struct TaskStateSpec {
  double distance_max = 70.7;    // metres; the field diagonal
  double density_radius = 10.0;  // metres; the observation distance beta
  double density_max = 4.0;      // robots
};

using TaskState = std::array<double, 3>;

// A robot's position and the cosine and sine of its heading, computed once per step for all
// its tasks.
struct RobotFrame {
  double x = 0.0, y = 0.0, cos_heading = 1.0, sin_heading = 0.0;
};
RobotFrame robot_frame(const sim::abstract::AbstractRobot& robot);

// atan2(y, x) in [-pi, pi] to within 1e-6 rad, about three times faster than std::atan2
// (octant reduction, then atan(w) = pi/4 + atan((w - 1) / (w + 1)) above tan(pi/8) and the
// odd Taylor series to w^13 on |w| <= tan(pi/8)). (0, 0) gives 0.
inline double fast_atan2(double y, double x);

// The state of task `poi` for robot `agent`, counting the other robots near the POI.
TaskState task_state(const TaskStateSpec& spec,
                     std::span<const sim::abstract::AbstractRobot> robots,
                     std::span<const domains::Poi> pois, std::size_t agent, std::size_t poi);
// The same when the count of other robots near the POI is already known.
TaskState task_state(const TaskStateSpec& spec, const sim::abstract::AbstractRobot& robot,
                     domains::Vec2 poi, int others_near);
inline TaskState task_state(const TaskStateSpec& spec, const RobotFrame& robot, domains::Vec2 poi,
                            int others_near);

// Joint tiling of (angle, distance, density): 4 * 12^3 features.
learners::TileCoder task_tile_coder(const TaskStateSpec& spec, int tiles = 11, int tilings = 4);

// ---- inline definitions (the HELM inner loop) ----

inline double fast_atan2(double y, double x) {
  constexpr double pi = std::numbers::pi;
  constexpr double tan_pi_8 = 0.41421356237309503;
  const double ax = std::abs(x);
  const double ay = std::abs(y);
  if (ax == 0.0 && ay == 0.0) return 0.0;
  // atan(small / large) in [0, pi/4].
  const bool swap = ay > ax;
  double w = swap ? ax / ay : ay / ax;
  double base = 0.0;
  if (w > tan_pi_8) {
    w = (w - 1.0) / (w + 1.0);
    base = pi / 4;
  }
  const double w2 = w * w;
  const double series =
      w *
      (1.0 + w2 * (-1.0 / 3 +
                   w2 * (1.0 / 5 + w2 * (-1.0 / 7 + w2 * (1.0 / 9 + w2 * (-1.0 / 11 + w2 / 13))))));
  double angle = base + series;
  if (swap) angle = pi / 2 - angle;
  if (x < 0.0) angle = pi - angle;
  return y < 0.0 ? -angle : angle;
}

inline TaskState task_state(const TaskStateSpec& spec, const RobotFrame& robot, domains::Vec2 poi,
                            int others_near) {
  const double dx = poi.x - robot.x;
  const double dy = poi.y - robot.y;
  // The POI in the robot's frame: forward along the heading, left to its left.
  const double forward = dx * robot.cos_heading + dy * robot.sin_heading;
  const double left = -dx * robot.sin_heading + dy * robot.cos_heading;
  const double d = std::sqrt(dx * dx + dy * dy);
  const double scaled = std::sqrt(std::min(d, spec.distance_max) / spec.distance_max);
  return {fast_atan2(left, forward), scaled,
          std::min(static_cast<double>(others_near), spec.density_max)};
}

}  // namespace icosa::coordination::helm
