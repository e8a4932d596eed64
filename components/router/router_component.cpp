#include "components/router/router_component.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "components/runtime/message_time.hpp"
#include "components/runtime/robot_ids_parameter.hpp"
#include "sim/config/atomic_file.hpp"
#include "sim/world/world_file.hpp"

namespace icosa::components::router {
namespace {

using coordination::domains::Vec2;

}  // namespace

RouterComponent::~RouterComponent() = default;

void RouterComponent::on_configure(runtime::Parameters& params) {
  const auto bounds = params.require<std::vector<double>>(
      "bounds_m", "[min_x, min_y, max_x, max_y] of the field, m", {0.0, 0.0, 1.0, 1.0});
  const sim::config::YamlField bounds_field = params.fields().child("bounds_m");
  if (bounds.size() != 4 || !(bounds[2] > bounds[0]) || !(bounds[3] > bounds[1])) {
    bounds_field.fail("needs [min_x, min_y, max_x, max_y] with max above min");
  }
  const auto world_file = params.get_input_file("world_file");
  std::vector<sim::world::Obstacle> obstacles;
  double radius = 1.0;
  if (!world_file.empty()) {
    const sim::world::WorldSpec spec = sim::world::load_world(world_file);
    obstacles = sim::world::world_obstacles(spec);
    if (!spec.robots.empty()) radius = coordination::routing::robot_footprint_radius(spec);
  }
  radius = params.get_in_range("robot_radius_m", radius, 0.0, 100.0);
  const double margin = params.get_in_range("margin_m", 0.3, 0.0, 100.0);
  map_ = std::make_unique<coordination::routing::ObstacleMap>(
      coordination::routing::FieldBounds{bounds[0], bounds[1], bounds[2], bounds[3]},
      std::move(obstacles), radius + margin);

  const auto planner = params.get<std::string>("planner", "rrt_connect");
  try {
    planner_.kind = coordination::routing::parse_planner_kind(planner);
  } catch (const std::invalid_argument& error) {
    params.fields().child("planner").fail(error.what());
  }
  planner_.time_budget_s = params.get_in_range("time_budget_s", 1.0, 1e-3, 600.0);
  planner_.cost_threshold_m = params.get_in_range("cost_threshold_m", 0.0, 0.0, 1e9);
  planner_.shortcut = params.get<bool>("shortcut", true);
  const auto seed = params.get<std::int64_t>("seed", 1);
  if (seed < 0) params.fields().child("seed").fail("must not be negative");
  seed_ = static_cast<std::uint64_t>(seed);
  if (!coordination::routing::seed_ompl(seed_)) {
    log("OMPL was seeded earlier in this process with another seed; RRT*/PRM* draw from "
        "that one");
  }
  tracking_.waypoint_tolerance_m = params.get_in_range("waypoint_tolerance_m", 1.5, 0.01, 1e3);
  tracking_.goal_tolerance_m = params.get_in_range("goal_tolerance_m", 1.0, 0.01, 1e3);
  tracking_.stray_m = params.get_in_range("stray_m", 3.0, 0.01, 1e3);
  tracking_.no_progress_s = params.get_in_range("no_progress_s", 30.0, 0.1, 1e6);
  tracking_.progress_m = params.get_in_range("progress_m", 1.0, 0.0, 1e3);
  escape_m_ = params.get_in_range("escape_m", 3.0, 0.0, 1e3);
  listed_ids_ = runtime::read_robot_ids(params);
  summary_file_ = params.get<std::string>("summary_file", "");

  paths_out_ = create_publisher(runtime::topics::path);
  goals_out_ = create_publisher(runtime::topics::goal);
  create_subscription(runtime::topics::poi_set, [this](const msg::PoiSet& p) { on_pois(p); });
  create_subscription(runtime::topics::task_assignment,
                      [this](const msg::TaskAssignment& a) { on_assignment(a); });
  create_subscription(runtime::topics::robot_state,
                      [this](const msg::RobotState& s) { on_state(s); });
}

RouterComponent::Robot& RouterComponent::robot_entry(std::uint32_t id) {
  std::lock_guard lock(counts_mutex_);
  const auto [entry, fresh] = robots_.try_emplace(id);
  if (fresh) entry->second.tracker = coordination::routing::RouteTracker(tracking_);
  return entry->second;
}

bool RouterComponent::routed(std::uint32_t id) const {
  return listed_ids_.empty() ||
         std::find(listed_ids_.begin(), listed_ids_.end(), id) != listed_ids_.end();
}

void RouterComponent::on_pois(const msg::PoiSet& set) {
  // Untrusted input (any program may publish a poi_set): POIs whose numbers are not finite are
  // left out (a robot assigned one has no path to it), and an observation radius that is not
  // a finite length >= 0 counts as 0 (the robot must reach the POI itself). A huge finite one
  // is fine: the obstacle map bounds its search (ObstacleMap::nearest_free).
  pois_.clear();
  std::size_t skipped = 0;
  for (const msg::Poi& poi : set.pois()) {
    if (!all_finite(poi)) {
      ++skipped;
      continue;
    }
    pois_[static_cast<std::int32_t>(poi.poi_id())] = {poi.position_m().x(), poi.position_m().y()};
  }
  const double radius = set.observation_radius_m();
  const bool radius_ok = std::isfinite(radius) && radius >= 0.0;
  observation_radius_m_ = radius_ok ? radius : 0.0;
  if (skipped > 0 || !radius_ok) {
    std::string problem;
    if (skipped > 0) {
      problem = fmt::format("left {} of its {} POIs out (not finite numbers)", skipped,
                            set.pois().size());
    }
    if (!radius_ok) {
      problem += fmt::format("{}took observation_radius_m {} as 0 (not a finite length >= 0)",
                             problem.empty() ? "" : "; ", radius);
    }
    report(runtime::StatusLevel::warning, "poi_set: " + problem);
  }
  for (auto& [id, robot] : robots_) {
    if (robot.poi >= 0 && robot.position && !robot.tracker.has_path()) {
      plan(id, robot, PlanReason::pois);
    }
  }
}

void RouterComponent::on_assignment(const msg::TaskAssignment& assignment) {
  const std::uint32_t id = assignment.robot_id();
  if (!routed(id)) return;
  Robot& robot = robot_entry(id);
  if (assignment.poi_id() == robot.poi) return;  // the coordinator repeats itself
  robot.poi = assignment.poi_id();
  robot.tracker.clear();
  robot.holding = false;
  if (robot.poi < 0) {
    if (robot.position) publish_goal(id, robot, *robot.position, tracking_.goal_tolerance_m);
    return;
  }
  if (robot.position && !pois_.empty()) plan(id, robot, PlanReason::assignment);
}

void RouterComponent::on_state(const msg::RobotState& state) {
  const std::uint32_t id = state.robot_id();
  if (!routed(id)) return;
  if (!all_finite(state.body_pose().position_m())) {  // untrusted input: no plan from NaN
    if (dropped_states_.count(id)) {
      report(runtime::StatusLevel::warning,
             fmt::format("dropped a robot_state of robot {}: its position is not a finite "
                         "number (later ones are dropped silently)",
                         id));
    }
    return;
  }
  Robot& robot = robot_entry(id);
  robot.position = Vec2{state.body_pose().position_m().x(), state.body_pose().position_m().y()};
  robot.time_s = runtime::seconds_of(state.stamp());
  if (robot.poi < 0 || pois_.empty()) return;
  if (robot.holding) {
    if (robot.time_s >= robot.retry_at_s) plan(id, robot, PlanReason::retry);
    return;
  }
  if (!robot.tracker.has_path()) {
    plan(id, robot, PlanReason::assignment);
    return;
  }
  switch (robot.tracker.update(*robot.position, robot.time_s)) {
    case coordination::routing::RouteEvent::advanced:
      ++robot.counts.waypoints_reached;
      publish_current_goal(id, robot);
      break;
    case coordination::routing::RouteEvent::finished:
      ++robot.counts.waypoints_reached;
      break;
    case coordination::routing::RouteEvent::strayed:
      plan(id, robot, PlanReason::strayed);
      break;
    case coordination::routing::RouteEvent::stalled:
      plan(id, robot, PlanReason::stalled);
      break;
    case coordination::routing::RouteEvent::none:
      break;
  }
}

void RouterComponent::plan(std::uint32_t id, Robot& robot, PlanReason reason) {
  coordination::routing::PlanResult result;
  const std::string problem = find_path(id, robot, result);
  std::lock_guard lock(counts_mutex_);
  if (problem.empty()) {
    follow(id, robot, reason, result);
  } else {
    hold(id, robot, problem);
  }
}

std::string RouterComponent::find_path(std::uint32_t id, const Robot& robot,
                                       coordination::routing::PlanResult& result) {
  const auto poi = pois_.find(robot.poi);
  if (poi == pois_.end()) return "is not in the poi_set";
  const auto start = map_->nearest_free(*robot.position, escape_m_);
  const auto goal = map_->nearest_free(poi->second, std::max(0.0, observation_radius_m_ - 0.1));
  if (!start) {
    return fmt::format(
        "cannot be left: the robot at ({:.2f}, {:.2f}) is inside an "
        "obstacle (no free point within {} m)",
        robot.position->x, robot.position->y, escape_m_);
  }
  if (!goal) {
    return fmt::format(
        "at ({:.2f}, {:.2f}) lies inside an obstacle (no free point within "
        "its observation radius)",
        poi->second.x, poi->second.y);
  }
  // A seed of its own per query: the same query sequence plans the same paths.
  const std::uint64_t query_seed = seed_ * 1'000'003ULL + id * 7'919ULL + queries_++;
  result = coordination::routing::plan_path(*map_, *start, *goal, planner_, query_seed);
  if (result.status != coordination::routing::PlanStatus::found) {
    return fmt::format("is out of reach: {} found no path from ({:.2f}, {:.2f}) in {} s",
                       coordination::routing::planner_kind_name(planner_.kind), start->x, start->y,
                       planner_.time_budget_s);
  }
  if (!(*start == *robot.position)) {
    result.waypoints.insert(result.waypoints.begin(), *robot.position);
  }
  return "";
}

void RouterComponent::hold(std::uint32_t id, Robot& robot, const std::string& problem) {
  ++robot.counts.no_path;
  robot.holding = true;
  robot.retry_at_s = robot.time_s + tracking_.no_progress_s;
  robot.tracker.clear();
  publish_goal(id, robot, *robot.position, tracking_.goal_tolerance_m);
  robot.reported = true;
  report(runtime::StatusLevel::error,
         fmt::format("no path for robot {} to POI {}: the POI {}; robot {} holds", id, robot.poi,
                     problem, id));
}

void RouterComponent::follow(std::uint32_t id, Robot& robot, PlanReason reason,
                             const coordination::routing::PlanResult& result) {
  if (robot.reported)
    report(runtime::StatusLevel::ok, fmt::format("robot {} has a path again", id));
  robot.reported = false;
  robot.holding = false;
  ++robot.counts.plans;
  if (reason == PlanReason::strayed) ++robot.counts.replans_strayed;
  if (reason == PlanReason::stalled) ++robot.counts.replans_stalled;
  if (reason == PlanReason::assignment && robot.counts.plans > 1) ++robot.counts.replans_assignment;
  robot.planning_times_s.push_back(result.planning_time_s);
  robot.tracker.set_path(result.waypoints, robot.time_s);
  publish_path(id, robot, result.waypoints);
  publish_current_goal(id, robot);
}

void RouterComponent::publish_path(std::uint32_t id, const Robot& robot,
                                   const std::vector<Vec2>& waypoints) {
  msg::Path path;
  path.robot_id(id);
  path.stamp(runtime::to_message_time(runtime::from_seconds(robot.time_s)));
  for (const Vec2& w : waypoints) {
    msg::Vector3 v;
    v.x(w.x);
    v.y(w.y);
    v.z(0.0);
    path.waypoints_m().push_back(v);
  }
  paths_out_.publish(path);
}

void RouterComponent::publish_current_goal(std::uint32_t id, const Robot& robot) {
  // An intermediate waypoint is passed, not stopped at: the locomotion's tolerance is half
  // the router's, so the router moves the goal on before the robot would stop.
  publish_goal(
      id, robot, robot.tracker.current_goal(),
      robot.tracker.at_last() ? tracking_.goal_tolerance_m : 0.5 * tracking_.waypoint_tolerance_m);
}

void RouterComponent::publish_goal(std::uint32_t id, const Robot& robot, Vec2 target,
                                   double tolerance_m) {
  msg::Goal goal;
  goal.robot_id(id);
  goal.stamp(runtime::to_message_time(runtime::from_seconds(robot.time_s)));
  goal.target_m().x(target.x);
  goal.target_m().y(target.y);
  goal.target_m().z(0.0);
  goal.tolerance_m(tolerance_m);
  goals_out_.publish(goal);
}

std::map<std::uint32_t, RouterComponent::Counts> RouterComponent::counts() const {
  std::lock_guard lock(counts_mutex_);
  std::map<std::uint32_t, Counts> out;
  for (const auto& [id, robot] : robots_) out[id] = robot.counts;
  return out;
}

void RouterComponent::on_finish() {
  if (!summary_file_.empty()) write_summary();
}

void RouterComponent::write_summary() const {
  nlohmann::ordered_json summary;
  summary["planner"] = coordination::routing::planner_kind_name(planner_.kind);
  summary["inflation_m"] = map_->inflation_m();
  summary["obstacles"] = map_->obstacles().size();
  nlohmann::ordered_json robots = nlohmann::ordered_json::array();
  for (const auto& [id, robot] : robots_) {
    double worst = 0.0, total = 0.0;
    for (const double t : robot.planning_times_s) {
      worst = std::max(worst, t);
      total += t;
    }
    robots.push_back(
        {{"robot_id", id},
         {"poi", robot.poi},
         {"plans", robot.counts.plans},
         {"replans",
          {{"assignment", robot.counts.replans_assignment},
           {"strayed", robot.counts.replans_strayed},
           {"stalled", robot.counts.replans_stalled}}},
         {"no_path", robot.counts.no_path},
         {"waypoints_reached", robot.counts.waypoints_reached},
         {"planning_time_s",
          {{"mean", robot.planning_times_s.empty() ? 0.0 : total / robot.planning_times_s.size()},
           {"max", worst}}}});
  }
  summary["robots"] = robots;
  sim::config::write_file_atomically(summary_file_, summary.dump(2) + "\n");
}

}  // namespace icosa::components::router
