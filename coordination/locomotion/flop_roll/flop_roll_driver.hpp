#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "coordination/locomotion/flop_roll/flop_roll_controller.hpp"
#include "sim/geometry/vec3_math.hpp"

// A robot's flop and roll along a route: the controller of flop_roll_controller.hpp aimed at
// the route's current waypoint, moving on when a waypoint is reached (or its time is up), and
// stopping at the last one: the one logic behind the headless playback and the DDS component.
namespace icosa::coordination::locomotion::flop_roll {

struct FlopRollWaypoint {
  sim::geometry::Vec3 goal_m;  // only x and y count
  // The robot moves on to the next waypoint once this one is within the tolerance, or (when
  // set) at this time, reached or not (the timed targets of Figure 5.15).
  std::optional<double> until_s;
};

struct FlopRollRoute {
  std::vector<FlopRollWaypoint> waypoints;  // at least one
  // Reached when the centre of mass is this close (horizontally); 0: never (learning).
  double tolerance_m = 0.0;
};

class FlopRollDriver {
 public:
  explicit FlopRollDriver(std::shared_ptr<const PooledFlopPolicy> policy);

  // A new route (a new goal or path); the robot rolls again if it had stopped.
  void set_route(FlopRollRoute route);

  // What to command now: targets (the controller's, or the model's rest lengths once the
  // last waypoint is reached: the robot stops), or nullopt (no route, or no face seen yet:
  // keep what it has).
  std::optional<std::vector<double>> update(const FlopRollSensing& now, double time_s);

  bool has_route() const { return !route_.waypoints.empty(); }
  bool reached() const { return reached_time_s_ >= 0.0; }
  double reached_time_s() const { return reached_time_s_; }
  std::size_t waypoints_passed() const { return next_ + (reached() ? 1 : 0); }
  const FlopRollRoute& route() const { return route_; }
  const FlopRollController& controller() const { return controller_; }

 private:
  std::shared_ptr<const PooledFlopPolicy> policy_;
  FlopRollController controller_;
  FlopRollRoute route_;
  std::size_t next_ = 0;  // the waypoint it rolls toward
  double reached_time_s_ = -1.0;
};

using sim::geometry::horizontal_distance;

}  // namespace icosa::coordination::locomotion::flop_roll
