#pragma once

// Follows one robot along its planned path: which waypoint it heads for, when it has reached
// one (advance), and when the path no longer serves (the robot strayed from it, or made no
// progress for a while): then the path must be planned again from where the robot is.

#include <cstddef>
#include <vector>

#include "coordination/domains/vec2.hpp"

namespace icosa::coordination::routing {

struct RouteTrackerSettings {
  double waypoint_tolerance_m = 1.5;  // a waypoint counts as reached this close
  double goal_tolerance_m = 1.0;      // the last one (the POI) this close
  double stray_m = 3.0;               // off the segment it should be on by more: strayed
  double no_progress_s = 30.0;        // no progress for this long: stalled
  double progress_m = 1.0;            // progress = this much closer to the current waypoint
};

enum class RouteEvent { none, advanced, finished, strayed, stalled };

class RouteTracker {
 public:
  explicit RouteTracker(RouteTrackerSettings settings = {}) : settings_(settings) {}

  // A new path (first waypoint: where the robot was when planned), heading for waypoint 1.
  void set_path(std::vector<domains::Vec2> waypoints, double time_s);
  void clear();
  bool has_path() const { return !waypoints_.empty(); }
  bool finished() const { return finished_; }
  const std::vector<domains::Vec2>& waypoints() const { return waypoints_; }
  std::size_t current_index() const { return current_; }
  // The waypoint the robot heads for (the last one once finished).
  domains::Vec2 current_goal() const { return waypoints_.at(current_); }
  bool at_last() const { return current_ + 1 == waypoints_.size(); }

  // The robot is at `position` at `time_s`. Reports at most one event per call: advanced
  // (now heading for the next waypoint), finished (within goal tolerance of the last), or
  // strayed / stalled (the caller should replan). Nothing after finished.
  RouteEvent update(domains::Vec2 position, double time_s);

 private:
  RouteTrackerSettings settings_;
  std::vector<domains::Vec2> waypoints_;
  std::size_t current_ = 0;
  bool finished_ = false;
  double best_distance_m_ = 0.0;  // to the current waypoint, since progress_since_s_
  double progress_since_s_ = 0.0;
  void head_for(std::size_t index, domains::Vec2 position, double time_s);
};

}  // namespace icosa::coordination::routing
