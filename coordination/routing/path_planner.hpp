#pragma once

// Plans a robot's path in the plane with OMPL 1.5: RRTConnect and then a shortcut pass by
// default; RRT* or PRM* with a time budget and an optional cost threshold. Only an exact
// solution counts (OMPL's approximate ones end short of the goal). Every edge is checked
// with the map's exact segment test, so a returned path never crosses an inflated obstacle.
//
// Randomness: the planner's samples come from a generator seeded by the query seed, so an
// RRTConnect query repeats exactly. RRT* and PRM* also draw (goal bias, roadmap expansion)
// from OMPL's process-wide generator; seed it once with seed_ompl() before any planner exists.

#include <cstdint>
#include <string>
#include <vector>

#include "coordination/domains/vec2.hpp"
#include "coordination/routing/obstacle_map.hpp"

namespace icosa::coordination::routing {

enum class PlannerKind { rrt_connect, rrt_star, prm_star };

// "rrt_connect" | "rrt_star" | "prm_star"; std::invalid_argument otherwise.
PlannerKind parse_planner_kind(const std::string& name);
std::string planner_kind_name(PlannerKind kind);

struct PlannerSettings {
  PlannerKind kind = PlannerKind::rrt_connect;
  // Most wall time one query may take [s]. RRTConnect stops at its first solution; RRT* and
  // PRM* use the whole budget unless a path at or below the cost threshold is found.
  double time_budget_s = 1.0;
  double cost_threshold_m = 0.0;  // RRT*/PRM*: stop at a path this short (0: none)
  bool shortcut = true;           // drop waypoints a straight free segment can skip
};

enum class PlanStatus { found, start_blocked, goal_blocked, no_path };
std::string plan_status_name(PlanStatus status);

struct PlanResult {
  PlanStatus status = PlanStatus::no_path;
  std::vector<domains::Vec2> waypoints;  // start first, goal last (found only)
  double length_m = 0.0;
  double planning_time_s = 0.0;
};

// A path from start to goal through the map's free space; a goal in plain sight is the
// straight segment (no planner runs). Blocked ends are reported as such (the router moves
// them to free space first).
PlanResult plan_path(const ObstacleMap& map, domains::Vec2 start, domains::Vec2 goal,
                     const PlannerSettings& settings, std::uint64_t query_seed);

// Seeds OMPL's process-wide generator (ompl::RNG::setSeed). Only the first call in a process
// takes effect, and only before any planner exists: returns whether `seed` is the seed in use.
bool seed_ompl(std::uint64_t seed);

// Shortens a free path: from each kept point, jump to the farthest point in sight among
// points every spacing_m along the path (deterministic; every kept waypoint is needed:
// the segment that would skip it is blocked).
std::vector<domains::Vec2> shortcut_path(const ObstacleMap& map,
                                         const std::vector<domains::Vec2>& path,
                                         double spacing_m = 0.25);

// Moves every interior waypoint to shorten its two segments while both stay free (pulls a
// path taut around the corners it bends at). Deterministic.
std::vector<domains::Vec2> tighten_path(const ObstacleMap& map, std::vector<domains::Vec2> path);

double path_length(const std::vector<domains::Vec2>& waypoints);

}  // namespace icosa::coordination::routing
