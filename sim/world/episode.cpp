#include "sim/world/episode.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/geometry/vec3_math.hpp"
#include "sim/world/world.hpp"

namespace icosa::sim::world {
namespace {

// Each robot at the start: its centre of mass and its controller's goal.
struct RobotStart {
  geometry::Vec3 centre_of_mass_m;
  std::optional<geometry::Vec3> goal_m;
};

void control_all(World& world, std::span<Controller* const> controllers, long instant) {
  for (std::size_t r = 0; r < controllers.size(); ++r) {
    if (controllers[r] == nullptr) continue;
    if (const auto command = controllers[r]->control(ControlInstant(world, r, instant))) {
      world.set_targets(r, command->targets_m, command->mask);
    }
  }
}

// Notes the time of every robot that has turned infeasible since the last call.
void note_infeasible(const World& world, std::vector<double>& infeasible_time_s) {
  for (std::size_t r = 0; r < infeasible_time_s.size(); ++r) {
    if (infeasible_time_s[r] < 0.0 && world.infeasible(r)) infeasible_time_s[r] = world.time_s();
  }
}

EpisodeOutcome outcome_of(const RobotStart& start, const RobotReading& end,
                          double infeasible_time_s) {
  EpisodeOutcome out;
  out.distance_m = horizontal_distance(start.centre_of_mass_m, end.centre_of_mass_m);
  out.infeasible = infeasible_time_s >= 0.0;
  out.infeasible_time_s = infeasible_time_s;
  out.end_time_s = end.time_s;
  if (start.goal_m) {
    out.start_distance_to_goal_m = horizontal_distance(start.centre_of_mass_m, *start.goal_m);
    out.end_distance_to_goal_m = horizontal_distance(end.centre_of_mass_m, *start.goal_m);
    out.distance_toward_goal_m = out.start_distance_to_goal_m - out.end_distance_to_goal_m;
  }
  if (!out.infeasible) out.score_m = start.goal_m ? out.distance_toward_goal_m : out.distance_m;
  return out;
}

}  // namespace

long steps_of(const World& world, double time_s) {
  return static_cast<long>(std::llround(time_s / world.spec().step_s));
}

long control_steps(const World& world, double control_period_s) {
  return std::max(1L, steps_of(world, control_period_s));
}

EpisodeSpec episode_of(const World& world, double duration_s, double control_period_s) {
  return {steps_of(world, duration_s), control_steps(world, control_period_s)};
}

std::vector<EpisodeOutcome> run_episode(World& world, std::span<Controller* const> controllers,
                                        const EpisodeSpec& spec, const EpisodeHook& hook) {
  const std::size_t robots = world.robot_count();
  if (controllers.size() != robots) {
    throw std::invalid_argument("episode: " + std::to_string(controllers.size()) +
                                " controllers for " + std::to_string(robots) + " robots");
  }
  std::vector<RobotStart> start(robots);
  for (std::size_t r = 0; r < robots; ++r) {
    start[r] = {world.read(r).centre_of_mass_m,
                controllers[r] ? controllers[r]->goal_m() : std::nullopt};
  }
  std::vector<double> infeasible_time_s(robots, -1.0);
  note_infeasible(world, infeasible_time_s);  // a restored state may be infeasible already
  if (hook) hook(0);
  for (long i = 0; i < spec.steps; ++i) {
    if (i % spec.control_every == 0) control_all(world, controllers, i / spec.control_every);
    world.step();
    note_infeasible(world, infeasible_time_s);
    if (hook) hook(i + 1);
  }
  if (spec.control_at_end && spec.steps % spec.control_every == 0) {
    control_all(world, controllers, spec.steps / spec.control_every);
  }
  std::vector<EpisodeOutcome> out;
  for (std::size_t r = 0; r < robots; ++r) {
    out.push_back(outcome_of(start[r], world.read(r), infeasible_time_s[r]));
  }
  return out;
}

}  // namespace icosa::sim::world
