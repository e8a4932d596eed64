#include "coordination/routing/path_planner.hpp"

#include "sim/config/enum_names.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <stdexcept>

namespace icosa::coordination::routing {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

domains::Vec2 point_of(const ob::State* state) {
  const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  return {s->values[0], s->values[1]};
}

// Every motion checked exactly against the map (no sampling resolution to slip through).
class SegmentValidator final : public ob::MotionValidator {
 public:
  SegmentValidator(const ob::SpaceInformationPtr& si, const ObstacleMap& map)
      : ob::MotionValidator(si), map_(map) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = map_.segment_free(point_of(s1), point_of(s2));
    (ok ? valid_ : invalid_)++;
    return ok;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(s1, s2)) return true;
    // The last free fraction along the motion, by bisection on the free prefix.
    const domains::Vec2 a = point_of(s1), b = point_of(s2);
    double free_t = 0.0, blocked_t = 1.0;
    for (int i = 0; i < 30; ++i) {
      const double mid = 0.5 * (free_t + blocked_t);
      (map_.segment_free(a, a + (b - a) * mid) ? free_t : blocked_t) = mid;
    }
    if (last_valid.first != nullptr)
      si_->getStateSpace()->interpolate(s1, s2, free_t, last_valid.first);
    last_valid.second = free_t;
    return false;
  }

 private:
  const ObstacleMap& map_;
};

// Uniform samples from a generator of the query's own seed.
class SeededSampler final : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint64_t seed)
      : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed % 4294967291ULL + 1));
  }
};

ob::PlannerPtr make_planner(PlannerKind kind, const ob::SpaceInformationPtr& si) {
  switch (kind) {
    case PlannerKind::rrt_connect:
      return std::make_shared<og::RRTConnect>(si);
    case PlannerKind::rrt_star:
      return std::make_shared<og::RRTstar>(si);
    case PlannerKind::prm_star:
      return std::make_shared<og::PRMstar>(si);
  }
  throw std::logic_error("unknown planner kind");
}

void quiet_ompl() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); });
}

}  // namespace

namespace {

constexpr sim::config::EnumNames<PlannerKind, 3> kPlannerNames{
    "planner",
    {{PlannerKind::rrt_connect, "rrt_connect"},
     {PlannerKind::rrt_star, "rrt_star"},
     {PlannerKind::prm_star, "prm_star"}},
    {" (", " | ", " | ", ")"}};

constexpr sim::config::EnumNames<PlanStatus, 4> kStatusNames{
    "plan status",
    {{PlanStatus::found, "found"},
     {PlanStatus::start_blocked, "start_blocked"},
     {PlanStatus::goal_blocked, "goal_blocked"},
     {PlanStatus::no_path, "no_path"}}};

}  // namespace

PlannerKind parse_planner_kind(const std::string& name) { return kPlannerNames.parse(name); }

std::string planner_kind_name(PlannerKind kind) { return std::string(kPlannerNames.name_of(kind)); }

std::string plan_status_name(PlanStatus status) {
  return std::string(kStatusNames.name_of(status));
}

bool seed_ompl(std::uint64_t seed) {
  static std::mutex mutex;
  static std::optional<std::uint64_t> used;
  std::lock_guard lock(mutex);
  quiet_ompl();
  if (!used) {
    // OMPL turns 0 into 1 itself; say so by using 1.
    const auto effective = static_cast<std::uint_fast32_t>(seed == 0 ? 1 : seed);
    ompl::RNG::setSeed(effective);
    used = seed == 0 ? 1 : seed;
  }
  return *used == (seed == 0 ? 1 : seed);
}

double path_length(const std::vector<domains::Vec2>& waypoints) {
  double length = 0.0;
  for (std::size_t i = 1; i < waypoints.size(); ++i)
    length += distance(waypoints[i - 1], waypoints[i]);
  return length;
}

std::vector<domains::Vec2> shortcut_path(const ObstacleMap& map,
                                         const std::vector<domains::Vec2>& path, double spacing_m) {
  if (path.size() <= 2) return path;
  // Points every spacing_m along the path, so a shortcut may leave it between two vertices.
  std::vector<domains::Vec2> waypoints{path.front()};
  for (std::size_t i = 1; i < path.size(); ++i) {
    const int pieces =
        std::max(1, static_cast<int>(std::ceil(distance(path[i - 1], path[i]) / spacing_m)));
    for (int k = 1; k <= pieces; ++k) {
      waypoints.push_back(k == pieces ? path[i]
                                      : path[i - 1] + (path[i] - path[i - 1]) *
                                                          (static_cast<double>(k) / pieces));
    }
  }
  std::vector<domains::Vec2> kept{waypoints.front()};
  std::size_t at = 0;
  while (at + 1 < waypoints.size()) {
    std::size_t next = at + 1;
    for (std::size_t j = waypoints.size() - 1; j > at + 1; --j) {
      if (map.segment_free(waypoints[at], waypoints[j])) {
        next = j;
        break;
      }
    }
    kept.push_back(waypoints[next]);
    at = next;
  }
  return kept;
}

std::vector<domains::Vec2> tighten_path(const ObstacleMap& map, std::vector<domains::Vec2> path) {
  // A pattern search per interior waypoint: step it in eight directions while that shortens
  // its two segments and keeps them free, halving the step down to 1 cm. It slides a bend
  // along an obstacle's inflated edge to where the path is taut.
  static constexpr double kDirections[8][2] = {{1, 0}, {-1, 0}, {0, 1},  {0, -1},
                                               {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    const domains::Vec2 a = path[i - 1], b = path[i + 1];
    domains::Vec2 w = path[i];
    double length = distance(a, w) + distance(w, b);
    for (double step = 1.0; step >= 0.01;) {
      bool moved = false;
      for (const auto& d : kDirections) {
        const domains::Vec2 p{w.x + step * d[0], w.y + step * d[1]};
        const double l = distance(a, p) + distance(p, b);
        if (l < length - 1e-9 && map.segment_free(a, p) && map.segment_free(p, b)) {
          w = p;
          length = l;
          moved = true;
          break;
        }
      }
      if (!moved) step *= 0.5;
    }
    path[i] = w;
  }
  return path;
}

namespace {

// The map's plane for OMPL: its bounds, the query's seeded sampler, and the obstacles as the
// validity and motion checks.
ob::SpaceInformationPtr space_of(const ObstacleMap& map, std::uint64_t query_seed) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, map.bounds().min_x);
  bounds.setHigh(0, map.bounds().max_x);
  bounds.setLow(1, map.bounds().min_y);
  bounds.setHigh(1, map.bounds().max_y);
  space->setBounds(bounds);
  space->setStateSamplerAllocator([query_seed](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSampler>(s, query_seed);
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&map](const ob::State* s) { return map.point_free(point_of(s)); });
  si->setMotionValidator(std::make_shared<SegmentValidator>(si, map));
  si->setup();
  return si;
}

// From start to goal, as short as may be (stopping early at the cost threshold, if any).
ob::ProblemDefinitionPtr problem_of(const ob::SpaceInformationPtr& si, domains::Vec2 start,
                                    domains::Vec2 goal, const PlannerSettings& settings) {
  ob::ScopedState<ob::RealVectorStateSpace> from(si->getStateSpace()), to(si->getStateSpace());
  from[0] = start.x;
  from[1] = start.y;
  to[0] = goal.x;
  to[1] = goal.y;
  auto problem = std::make_shared<ob::ProblemDefinition>(si);
  problem->setStartAndGoalStates(from, to, 1e-9);
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  // OMPL's default threshold (0) is never met: RRT*/PRM* then use the whole budget.
  if (settings.cost_threshold_m > 0.0)
    objective->setCostThreshold(ob::Cost(settings.cost_threshold_m));
  problem->setOptimizationObjective(objective);
  return problem;
}

// The solution's waypoints, its ends exactly the query's, shortcut and tightened when asked.
std::vector<domains::Vec2> waypoints_of(const ob::ProblemDefinition& problem,
                                        const ObstacleMap& map, domains::Vec2 start,
                                        domains::Vec2 goal, bool shortcut) {
  const auto path = std::static_pointer_cast<og::PathGeometric>(problem.getSolutionPath());
  std::vector<domains::Vec2> waypoints;
  for (std::size_t i = 0; i < path->getStateCount(); ++i) {
    waypoints.push_back(point_of(path->getState(i)));
  }
  waypoints.front() = start;
  waypoints.back() = goal;
  // Each pass can only shorten the path; a few settle it.
  for (int pass = 0; shortcut && pass < 8; ++pass) {
    const double length = path_length(waypoints);
    waypoints = tighten_path(map, shortcut_path(map, waypoints));
    if (path_length(waypoints) > length - 1e-4) break;
  }
  return waypoints;
}

}  // namespace

PlanResult plan_path(const ObstacleMap& map, domains::Vec2 start, domains::Vec2 goal,
                     const PlannerSettings& settings, std::uint64_t query_seed) {
  quiet_ompl();
  const auto began = std::chrono::steady_clock::now();
  PlanResult result;
  const auto finish = [&](PlanStatus status) {
    result.status = status;
    result.planning_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    return result;
  };
  if (!map.point_free(start)) return finish(PlanStatus::start_blocked);
  if (!map.point_free(goal)) return finish(PlanStatus::goal_blocked);
  if (map.segment_free(start, goal)) {  // in sight: nothing to plan
    result.waypoints = {start, goal};
    result.length_m = distance(start, goal);
    return finish(PlanStatus::found);
  }
  const ob::SpaceInformationPtr si = space_of(map, query_seed);
  const ob::ProblemDefinitionPtr problem = problem_of(si, start, goal, settings);
  const ob::PlannerPtr planner = make_planner(settings.kind, si);
  planner->setProblemDefinition(problem);
  planner->setup();
  const ob::PlannerStatus status =
      planner->solve(ob::timedPlannerTerminationCondition(settings.time_budget_s));
  if (status != ob::PlannerStatus::EXACT_SOLUTION) return finish(PlanStatus::no_path);
  result.waypoints = waypoints_of(*problem, map, start, goal, settings.shortcut);
  result.length_m = path_length(result.waypoints);
  return finish(PlanStatus::found);
}

}  // namespace icosa::coordination::routing
