#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "sim/world/world.hpp"

namespace icosa::sim {

// A headless, deterministic episode of robot 0 of a world, for learners.
struct EpisodeSpec {
  double duration_s = 10.0;
  double control_period_s = 0.1;  // the controller runs at this period
  std::optional<Vec3> goal_m;     // for distance_toward_goal_m
  double trajectory_period_s = 0.05;
};

struct TrajectorySample {
  double time_s = 0.0;
  Vec3 centre_of_mass_m;
};

struct EpisodeResult {
  double distance_m = 0.0;              // horizontal, start to end of the centre of mass
  double distance_toward_goal_m = 0.0;  // how much closer to the goal (0 without one)
  bool infeasible = false;              // stopped early: a muscle over its limit at 1.1 m
  double end_time_s = 0.0;              // the duration, or when it became infeasible
  // What a learner scores: distance_toward_goal_m with a goal, else
  // distance_m; 0 for an infeasible episode (the distances above still say
  // how far it got before the failure).
  double score_m = 0.0;
  std::vector<TrajectorySample> trajectory;
  RobotReading final_reading;
};

// Sets robot 0's motor targets from what it senses: fill `targets_m` (24
// values) and `mask`. Called at t = 0 and every control period.
using Controller = std::function<void(const RobotReading& now, std::vector<double>& targets_m,
                                      std::uint32_t& mask)>;

// Resets `world` and runs one episode (stops early when infeasible).
EpisodeResult run_episode(World& world, const Controller& controller, const EpisodeSpec& spec);

// Runs one episode per controller, in parallel on `threads` threads (0: all
// cores), each thread with a World of its own built from `world_spec`.
// Results are in the controllers' order and do not depend on `threads`.
std::vector<EpisodeResult> run_episodes(const WorldSpec& world_spec,
                                        const std::vector<Controller>& controllers,
                                        const EpisodeSpec& spec, unsigned threads = 0);

}  // namespace icosa::sim
