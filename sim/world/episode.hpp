#pragma once

#include <functional>
#include <span>
#include <vector>

#include "sim/world/controller.hpp"

// The one episode loop: every learner, `icosa sim`, the policy analyses and trials step a
// world through it, with their robots' controllers (sim/world/controller.hpp) plugged in.
namespace icosa::sim::world {

class World;

// An episode's clock, in steps of the world: how many to take from the world's current
// state, and how many between control instants (make one with episode_of).
struct EpisodeSpec {
  long steps = 0;
  long control_every = 1;
  // Also run the controllers at the last instant, when it falls on a control instant (the
  // commands act on no step; what a controller records about itself, as a route's progress,
  // sees that instant too). `icosa sim` does; learners and analyses do not.
  bool control_at_end = false;
};

// An episode of `duration_s` with a controller every `control_period_s` (both rounded to
// whole steps of the world).
EpisodeSpec episode_of(const World& world, double duration_s, double control_period_s);
// The steps of `time_s` at the world's step (rounded).
long steps_of(const World& world, double time_s);
// The steps between control instants: the period's, and at least one.
long control_steps(const World& world, double control_period_s);

// Infeasibility, one rule for every episode: a robot that turns infeasible (a muscle over
// its tension limit while fully let out) scores 0, and the episode goes on to its end for
// every robot, that one included (its controller still runs; in a world of several robots
// the others are not cut short, and a learner's batch of robots is scored as each would be
// alone). Its outcome says when it turned infeasible; its distances are those at the end.
struct EpisodeOutcome {
  // What a learner gets: distance_toward_goal_m when the controller has a goal, else
  // distance_m; 0 when infeasible.
  double score_m = 0.0;
  double distance_m = 0.0;  // horizontal, start to end of the centre of mass
  bool infeasible = false;
  double infeasible_time_s = -1.0;  // when it turned infeasible (-1: never)
  double end_time_s = 0.0;          // the world's time at the end
  // Horizontal distances of the centre of mass to the controller's goal at the start and the
  // end, and how much closer it got (all 0 without a goal).
  double start_distance_to_goal_m = 0.0, end_distance_to_goal_m = 0.0;
  double distance_toward_goal_m = 0.0;
};

// Called with the number of steps taken: 0 before the first, then after every step (to
// sample a trajectory, observe physical checks, report progress).
using EpisodeHook = std::function<void(long steps_done)>;

// Steps `world` from its current state for spec.steps steps. controllers[r] (nullptr: none)
// controls robot r at every control instant k (steps k * spec.control_every, k = 0, 1, ...,
// before that step); it is called for every robot in order, and its command is applied at
// once. Returns each robot's outcome. Same world state, same controllers: same outcomes, bit
// for bit.
std::vector<EpisodeOutcome> run_episode(World& world, std::span<Controller* const> controllers,
                                        const EpisodeSpec& spec, const EpisodeHook& hook = {});

}  // namespace icosa::sim::world
