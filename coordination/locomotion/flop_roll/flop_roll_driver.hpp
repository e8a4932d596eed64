#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "coordination/locomotion/flop_roll/final_approach.hpp"
#include "coordination/locomotion/flop_roll/flop_roll_controller.hpp"
#include "sim/geometry/vec3_math.hpp"

// A robot's flop and roll along a route: the controller of flop_roll_controller.hpp aimed at
// the route's current waypoint, moving on when a waypoint is reached (or its time is up), and
// the final approach to the last one (final_approach.hpp), where it stops: the one logic
// behind the headless playback and the DDS component.
namespace icosa::coordination::locomotion::flop_roll {

struct FlopRollWaypoint {
  sim::geometry::Vec3 goal_m;  // only x and y count
  // The robot moves on to the next waypoint once this one is within the tolerance, or it has
  // passed it (beyond it along the leg that leads there, within kPassedWithin tolerances: a
  // robot that flops in half-metre steps would otherwise circle every waypoint it misses by
  // a little), or (when set) at this time, reached or not (the timed targets of Figure 5.15).
  std::optional<double> until_s;
};

constexpr double kPassedWithin = 3.0;

// Within this distance of its last waypoint a robot makes the final approach
// (final_approach.hpp): about four flops.
constexpr double kDefaultApproachRadiusM = 2.0;

struct FlopRollRoute {
  std::vector<FlopRollWaypoint> waypoints;  // at least one
  // The last waypoint is reached when the robot has settled on a face with its centre of mass
  // this close (horizontally); the others when the centre passes this close. 0: never
  // (learning).
  double tolerance_m = 0.0;
  // Within this distance of the last waypoint the robot makes the final approach
  // (final_approach.hpp): it settles, then flops one side at a time. 0: no approach; it holds
  // its motors as soon as it rests on a face within the tolerance, and rolls on past it
  // otherwise. Only with a tolerance.
  double approach_radius_m = kDefaultApproachRadiusM;
};

class FlopRollDriver {
 public:
  explicit FlopRollDriver(std::shared_ptr<const PooledFlopPolicy> policy);

  // A new route (a new goal or path); the robot rolls again if it had stopped.
  void set_route(FlopRollRoute route);

  // What to command now: targets (the controller's or the final approach's; once the last
  // waypoint is reached, the hold: the robot stops), or nullopt (no route, no face seen yet,
  // or stopped: keep what it has).
  std::optional<std::vector<double>> update(const FlopRollSensing& now, double time_s);

  bool has_route() const { return !route_.waypoints.empty(); }
  bool reached() const { return reached_time_s_ >= 0.0; }
  double reached_time_s() const { return reached_time_s_; }
  std::size_t waypoints_passed() const { return next_ + (reached() ? 1 : 0); }
  const FlopRollRoute& route() const { return route_; }
  const FlopRollController& controller() const { return controller_; }
  const FinalApproach& approach() const { return approach_; }

 private:
  std::shared_ptr<const PooledFlopPolicy> policy_;
  FlopRollController controller_;
  FinalApproach approach_;
  bool approaching_ = false;  // within the approach radius of the last waypoint (it stays so)
  FlopRollRoute route_;
  // Whether the robot, `distance` from waypoint w (the next), has passed it.
  bool passed(const FlopRollWaypoint& w, double distance,
              const sim::geometry::Vec3& position) const;

  std::size_t next_ = 0;                            // the waypoint it rolls toward
  std::optional<sim::geometry::Vec3> route_start_;  // where it was when the route began
  double reached_time_s_ = -1.0;
};

using sim::geometry::horizontal_distance;

}  // namespace icosa::coordination::locomotion::flop_roll
