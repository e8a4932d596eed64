#include "coordination/routing/route_tracker.hpp"

#include "coordination/routing/obstacle_map.hpp"

namespace icosa::coordination::routing {

void RouteTracker::set_path(std::vector<domains::Vec2> waypoints, double time_s) {
  waypoints_ = std::move(waypoints);
  finished_ = false;
  if (waypoints_.empty()) return;
  head_for(waypoints_.size() > 1 ? 1 : 0, waypoints_.front(), time_s);
}

void RouteTracker::clear() {
  waypoints_.clear();
  current_ = 0;
  finished_ = false;
}

void RouteTracker::head_for(std::size_t index, domains::Vec2 position, double time_s) {
  current_ = index;
  best_distance_m_ = distance(position, waypoints_[current_]);
  progress_since_s_ = time_s;
}

RouteEvent RouteTracker::update(domains::Vec2 position, double time_s) {
  if (waypoints_.empty() || finished_) return RouteEvent::none;
  const double to_goal = distance(position, waypoints_[current_]);
  if (at_last() ? to_goal <= settings_.goal_tolerance_m
                : to_goal <= settings_.waypoint_tolerance_m) {
    if (at_last()) {
      finished_ = true;
      return RouteEvent::finished;
    }
    head_for(current_ + 1, position, time_s);
    return RouteEvent::advanced;
  }
  const domains::Vec2 from = waypoints_[current_ == 0 ? 0 : current_ - 1];
  if (point_segment_distance(position, from, waypoints_[current_]) > settings_.stray_m) {
    return RouteEvent::strayed;
  }
  if (to_goal <= best_distance_m_ - settings_.progress_m) {
    best_distance_m_ = to_goal;
    progress_since_s_ = time_s;
  } else if (time_s - progress_since_s_ >= settings_.no_progress_s) {
    progress_since_s_ = time_s;  // one report per stall
    return RouteEvent::stalled;
  }
  return RouteEvent::none;
}

}  // namespace icosa::coordination::routing
