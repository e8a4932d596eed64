#include "coordination/locomotion/flop_roll/flop_roll_driver.hpp"

#include <cmath>
#include <stdexcept>

namespace icosa::coordination::locomotion::flop_roll {

FlopRollDriver::FlopRollDriver(std::shared_ptr<const PooledFlopPolicy> policy)
    : policy_(policy), controller_(policy), approach_(policy) {}

void FlopRollDriver::set_route(FlopRollRoute route) {
  if (route.waypoints.empty())
    throw std::invalid_argument("flop and roll: a route without waypoints");
  if (!(route.tolerance_m >= 0.0)) throw std::invalid_argument("flop and roll: negative tolerance");
  if (!(route.approach_radius_m >= 0.0)) {
    throw std::invalid_argument("flop and roll: negative approach radius");
  }
  route_ = std::move(route);
  next_ = 0;
  route_start_.reset();
  reached_time_s_ = -1.0;
  approaching_ = false;
  approach_.restart();
}

bool FlopRollDriver::passed(const FlopRollWaypoint& w, double distance,
                            const sim::geometry::Vec3& position) const {
  if (route_.tolerance_m <= 0.0 || distance > kPassedWithin * route_.tolerance_m) return false;
  const sim::geometry::Vec3 from = next_ == 0 ? *route_start_ : route_.waypoints[next_ - 1].goal_m;
  const double along = (position.x - w.goal_m.x) * (w.goal_m.x - from.x) +
                       (position.y - w.goal_m.y) * (w.goal_m.y - from.y);
  return along > 0.0;
}

std::optional<std::vector<double>> FlopRollDriver::update(const FlopRollSensing& now,
                                                          double time_s) {
  if (route_.waypoints.empty()) return std::nullopt;
  if (reached()) return std::nullopt;  // stopped: the hold was commanded
  const auto& waypoints = route_.waypoints;
  if (!route_start_) route_start_ = now.position_m;
  // Move on past every waypoint before the last that is reached, passed, or whose time is up.
  while (next_ + 1 < waypoints.size()) {
    const FlopRollWaypoint& w = waypoints[next_];
    const double distance = horizontal_distance(now.position_m, w.goal_m);
    const bool close = route_.tolerance_m > 0.0 && distance <= route_.tolerance_m;
    const bool time_up = w.until_s && time_s >= *w.until_s;
    if (!(close || time_up || passed(w, distance, now.position_m))) break;
    ++next_;
  }
  const FlopRollWaypoint& target = waypoints[next_];
  const bool last = next_ + 1 == waypoints.size();
  if (!last || route_.tolerance_m <= 0.0) return controller_.update(now, target.goal_m);
  const double distance = horizontal_distance(now.position_m, target.goal_m);
  if (route_.approach_radius_m <= 0.0) {
    // No approach: stop where it is once on a face within the tolerance.
    if (distance > route_.tolerance_m || controller_.base_face(now) < 0) {
      return controller_.update(now, target.goal_m);
    }
    reached_time_s_ = time_s;
    return hold_targets(policy_->model(), now);
  }
  const double radius = std::max(route_.approach_radius_m, route_.tolerance_m);
  approaching_ = distance <= radius || (approaching_ && approach_.holding());
  if (!approaching_) return controller_.update(now, target.goal_m);
  auto targets =
      approach_.update(now, controller_.base_face(now), time_s, target.goal_m, route_.tolerance_m);
  if (approach_.arrived()) reached_time_s_ = time_s;
  return targets;
}

}  // namespace icosa::coordination::locomotion::flop_roll
