#include "coordination/locomotion/flop_roll/flop_roll_driver.hpp"

#include <cmath>
#include <stdexcept>

namespace icosa::coordination::locomotion::flop_roll {

FlopRollDriver::FlopRollDriver(std::shared_ptr<const PooledFlopPolicy> policy)
    : policy_(policy), controller_(policy) {}

void FlopRollDriver::set_route(FlopRollRoute route) {
  if (route.waypoints.empty())
    throw std::invalid_argument("flop and roll: a route without waypoints");
  if (!(route.tolerance_m >= 0.0)) throw std::invalid_argument("flop and roll: negative tolerance");
  route_ = std::move(route);
  next_ = 0;
  reached_time_s_ = -1.0;
}

std::optional<std::vector<double>> FlopRollDriver::update(const FlopRollSensing& now,
                                                          double time_s) {
  if (route_.waypoints.empty()) return std::nullopt;
  if (reached()) return std::nullopt;  // stopped: the rest lengths were commanded
  const auto& waypoints = route_.waypoints;
  // Move on past every waypoint that is reached or whose time is up.
  for (;;) {
    const FlopRollWaypoint& w = waypoints[next_];
    const bool last = next_ + 1 == waypoints.size();
    const bool close = route_.tolerance_m > 0.0 &&
                       horizontal_distance(now.position_m, w.goal_m) <= route_.tolerance_m;
    if (close && last) {
      reached_time_s_ = time_s;
      std::vector<double> rest;
      for (const auto& muscle : policy_->model().muscles) rest.push_back(muscle.rest_length_m);
      return rest;
    }
    const bool time_up = w.until_s && time_s >= *w.until_s;
    if (last || !(close || time_up)) break;
    ++next_;
  }
  return controller_.update(now, waypoints[next_].goal_m);
}

}  // namespace icosa::coordination::locomotion::flop_roll
