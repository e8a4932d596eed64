#include "sim/abstract/abstract_world.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace icosa::sim::abstract {

double wrap_angle(double angle_rad) {
  constexpr double pi = std::numbers::pi;
  if (angle_rad > -pi && angle_rad <= pi) return angle_rad;
  double wrapped = std::remainder(angle_rad, 2.0 * pi);  // in [-pi, pi]
  if (wrapped <= -pi) wrapped += 2.0 * pi;
  return wrapped;
}

AbstractWorld::AbstractWorld(AbstractWorldSpec spec) : spec_(std::move(spec)) {
  if (!(spec_.width_m > 0.0) || !(spec_.height_m > 0.0)) {
    throw std::invalid_argument("rolling world: the field must have a positive width and height");
  }
  if (!(spec_.speed_m_s >= 0.0)) throw std::invalid_argument("rolling world: negative speed");
  for (const double v : spec_.speed_by_heading_m_s) {
    if (!(v >= 0.0)) throw std::invalid_argument("rolling world: negative speed by heading");
  }
  if (!(spec_.max_turn_rad >= 0.0)) throw std::invalid_argument("rolling world: negative max turn");
  if (!(spec_.step_s > 0.0)) throw std::invalid_argument("rolling world: step must be positive");
  check_robots();
  resize_state();
}

void AbstractWorld::check_robots() const {
  for (std::size_t i = 0; i < spec_.robots.size(); ++i) {
    const AbstractRobot& r = spec_.robots[i];
    if (!(r.x_m >= 0.0 && r.x_m <= spec_.width_m && r.y_m >= 0.0 && r.y_m <= spec_.height_m) ||
        !std::isfinite(r.heading_rad)) {
      throw std::invalid_argument("rolling world: robot " + std::to_string(i) + " at (" +
                                  std::to_string(r.x_m) + ", " + std::to_string(r.y_m) +
                                  ") is outside the field");
    }
  }
}

void AbstractWorld::resize_state() {
  for (AbstractRobot& r : spec_.robots) r.heading_rad = wrap_angle(r.heading_rad);
  const std::size_t n = spec_.robots.size();
  turns_.assign(n, 0.0);
  stopped_.assign(n, 0);
  velocity_.assign(n, Velocity{});
}

void AbstractWorld::set_turn(std::size_t robot, double turn_rad) {
  turns_.at(robot) = std::clamp(turn_rad, -spec_.max_turn_rad, spec_.max_turn_rad);
}

void AbstractWorld::steer_toward(std::size_t robot, double x_m, double y_m) {
  const AbstractRobot& r = spec_.robots.at(robot);
  const double dx = x_m - r.x_m;
  const double dy = y_m - r.y_m;
  if (dx == 0.0 && dy == 0.0) {
    set_turn(robot, 0.0);
    return;
  }
  set_turn(robot, wrap_angle(std::atan2(dy, dx) - r.heading_rad));
}

void AbstractWorld::stop(std::size_t robot, bool stopped) { stopped_.at(robot) = stopped ? 1 : 0; }

double AbstractWorld::speed_at(double heading_rad) const {
  const auto& table = spec_.speed_by_heading_m_s;
  if (table.empty()) return spec_.speed_m_s;
  const double pi = std::numbers::pi;
  double turns = heading_rad / (2.0 * pi);
  turns -= std::floor(turns);  // [0, 1)
  const double at = turns * static_cast<double>(table.size());
  const auto k = static_cast<std::size_t>(std::floor(at)) % table.size();
  const double f = at - std::floor(at);
  return (1.0 - f) * table[k] + f * table[(k + 1) % table.size()];
}

void AbstractWorld::step() {
  const double w = spec_.width_m;
  const double h = spec_.height_m;
  for (std::size_t i = 0; i < spec_.robots.size(); ++i) {
    AbstractRobot& r = spec_.robots[i];
    if (stopped_[i]) {
      velocity_[i] = Velocity{};
      continue;
    }
    r.heading_rad = wrap_angle(r.heading_rad + turns_[i]);
    const double reach = speed_at(r.heading_rad) * spec_.step_s;
    const double dx = reach * std::cos(r.heading_rad);
    const double dy = reach * std::sin(r.heading_rad);
    // The fraction of the roll that stays inside the field.
    double f = 1.0;
    if (r.x_m + dx > w) f = std::min(f, (w - r.x_m) / dx);
    if (r.x_m + dx < 0.0) f = std::min(f, -r.x_m / dx);
    if (r.y_m + dy > h) f = std::min(f, (h - r.y_m) / dy);
    if (r.y_m + dy < 0.0) f = std::min(f, -r.y_m / dy);
    f = std::max(f, 0.0);
    const double old_x = r.x_m;
    const double old_y = r.y_m;
    r.x_m = std::clamp(r.x_m + f * dx, 0.0, w);
    r.y_m = std::clamp(r.y_m + f * dy, 0.0, h);
    velocity_[i] = Velocity{(r.x_m - old_x) / spec_.step_s, (r.y_m - old_y) / spec_.step_s};
  }
  ++steps_;
  time_s_ = static_cast<double>(steps_) * spec_.step_s;
}

void AbstractWorld::reset(std::vector<AbstractRobot> robots) {
  std::swap(spec_.robots, robots);
  try {
    check_robots();
  } catch (...) {
    std::swap(spec_.robots, robots);  // keep the world as it was
    throw;
  }
  resize_state();
  time_s_ = 0.0;
  steps_ = 0;
}

}  // namespace icosa::sim::abstract
