#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "components/finite_sample.hpp"
#include "components/runtime/component.hpp"
#include "coordination/routing/obstacle_map.hpp"
#include "coordination/routing/path_planner.hpp"
#include "coordination/routing/route_tracker.hpp"

namespace icosa::components::router {

// Routes every robot to the POI the coordinator assigned it, around the mission's obstacles
// (OMPL, coordination::routing::plan_path). For each robot it publishes its path (waypoints, on
// `path`) and the waypoint it heads for now (on `goal`), advances the goal as the robot
// reaches each waypoint, and plans again from where the robot is when the assignment changes,
// when the robot strays from its path or when it makes no progress for a while. With no path
// it reports a component_status error naming the robot and the POI and holds the robot (a
// goal where it stands), and tries again after no_progress_s.
//
// Time is robot_state's stamps (the world's clock). Robot ends inside an inflated obstacle
// are first moved to the nearest free point (within escape_m for the robot, within the POI's
// observation radius for the POI: observing it is enough).
//
// Parameters: bounds_m [min_x, min_y, max_x, max_y] (required: the field), world_file (its
// obstacles; none without it), robot_radius_m (default: the largest robot of world_file, its
// nodes' reach from the centre plus the rod radius; else 1.0), margin_m 0.3 (inflation =
// radius + margin), planner rrt_connect | rrt_star | prm_star, time_budget_s 1,
// cost_threshold_m 0 (none), shortcut true, seed 1, waypoint_tolerance_m 1.5,
// goal_tolerance_m 1.0, stray_m 3, no_progress_s 30, progress_m 1, escape_m 3,
// robot_ids (default: every robot assigned), summary_file "" (else, at shutdown: per robot
// plans, replans by reason, failures, planning times).
class RouterComponent final : public runtime::Component {
 public:
  using Component::Component;
  ~RouterComponent() override;

  struct Counts {
    long plans = 0, replans_assignment = 0, replans_strayed = 0, replans_stalled = 0, no_path = 0,
         waypoints_reached = 0;
  };
  // Read after shutdown (or from callbacks).
  std::map<std::uint32_t, Counts> counts() const;
  const coordination::routing::ObstacleMap& map() const { return *map_; }

 private:
  struct Robot {
    std::optional<coordination::domains::Vec2> position;
    double time_s = 0.0;
    std::int32_t poi = -1;
    coordination::routing::RouteTracker tracker;
    bool holding = false;     // no path: held where it stands
    double retry_at_s = 0.0;  // when holding
    bool reported = false;    // its last plan failed and was reported
    Counts counts;
    std::vector<double> planning_times_s;
  };

  // Why a robot is planned for (the replans are counted by reason).
  enum class PlanReason { assignment, pois, strayed, stalled, retry };

  void on_configure(runtime::Parameters& params) override;
  void on_finish() override;
  void on_assignment(const msg::TaskAssignment& assignment);
  void on_pois(const msg::PoiSet& pois);
  void on_state(const msg::RobotState& state);
  bool routed(std::uint32_t id) const;
  Robot& robot_entry(std::uint32_t id);  // created with the tracking settings
  // Plans robot `id` to its POI from its position (a failure is reported and holds it).
  void plan(std::uint32_t id, Robot& robot, PlanReason reason);
  // Plans from the robot's free start to its POI's free goal into `result`; what went wrong
  // (said of the POI), or "" when a path was found.
  std::string find_path(std::uint32_t id, const Robot& robot,
                        coordination::routing::PlanResult& result);
  // No path: counts it, holds the robot where it stands and reports the problem.
  void hold(std::uint32_t id, Robot& robot, const std::string& problem);
  // A path: counts the plan (by reason), sets it on the tracker and publishes it.
  void follow(std::uint32_t id, Robot& robot, PlanReason reason,
              const coordination::routing::PlanResult& result);
  void publish_path(std::uint32_t id, const Robot& robot,
                    const std::vector<coordination::domains::Vec2>& waypoints);
  void publish_goal(std::uint32_t id, const Robot& robot, coordination::domains::Vec2 target,
                    double tolerance_m);
  void publish_current_goal(std::uint32_t id, const Robot& robot);
  void write_summary() const;

  std::unique_ptr<coordination::routing::ObstacleMap> map_;
  coordination::routing::PlannerSettings planner_;
  coordination::routing::RouteTrackerSettings tracking_;
  std::uint64_t seed_ = 1;
  double escape_m_ = 3.0;
  std::vector<std::uint32_t> listed_ids_;
  std::map<std::int32_t, coordination::domains::Vec2> pois_;
  double observation_radius_m_ = 0.0;
  std::map<std::uint32_t, Robot> robots_;
  long queries_ = 0;
  std::string summary_file_;
  mutable std::mutex counts_mutex_;
  runtime::Publisher<msg::Path> paths_out_;
  runtime::Publisher<msg::Goal> goals_out_;
  DroppedSamples dropped_states_;  // non-finite robot_states, warned once per robot
};

}  // namespace icosa::components::router
