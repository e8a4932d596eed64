#include "coordination/locomotion/openloop_evaluator.hpp"

#include <cmath>
#include <stdexcept>

#include "coordination/locomotion/periodic_signal.hpp"
#include "sim/world/world.hpp"

namespace icosa::locomotion {

OpenLoopEvaluator::OpenLoopEvaluator(OpenLoopSetup setup) : setup_(std::move(setup)) {
  if (setup_.batch == 0) throw std::invalid_argument("open-loop evaluator: batch must be >= 1");
}

OpenLoopEvaluator::~OpenLoopEvaluator() = default;

sim::World& OpenLoopEvaluator::world_for(std::size_t robots) {
  for (auto& world : worlds_) {
    if (world->robot_count() == robots) return *world;
  }
  sim::WorldSpec spec;
  spec.terrain = setup_.terrain;
  spec.step_s = setup_.step_s;
  spec.actuation_noise_percent = setup_.actuation_noise_percent;
  spec.seed = setup_.seed;
  spec.threads = setup_.threads;
  spec.robots_collide = false;
  // Every robot starts at the same place: they do not collide, and the same coordinates
  // give each robot the very arithmetic it would get alone (a shifted start rounds
  // differently, and a rolling robot's path amplifies the last bit).
  spec.robots.assign(robots, setup_.robot);
  worlds_.push_back(std::make_unique<sim::World>(std::move(spec)));
  return *worlds_.back();
}

std::vector<TeamOutcome> OpenLoopEvaluator::run(
    const std::vector<std::vector<const coevolution::Genome*>>& genomes) {
  std::vector<TeamOutcome> out;
  for (std::size_t first = 0; first < genomes.size(); first += setup_.batch) {
    const std::size_t count = std::min(setup_.batch, genomes.size() - first);
    const auto batch = run_batch(genomes, first, count);
    out.insert(out.end(), batch.begin(), batch.end());
  }
  return out;
}

std::vector<TeamOutcome> OpenLoopEvaluator::run_batch(
    const std::vector<std::vector<const coevolution::Genome*>>& genomes, std::size_t first,
    std::size_t count) {
  sim::World& world = world_for(count);
  world.reset();
  const sim::MotorSpec& motor = setup_.robot.model.motor;
  const std::size_t muscles = setup_.robot.model.muscles.size();
  std::vector<std::vector<PeriodicSignal>> signals(count);
  for (std::size_t r = 0; r < count; ++r) {
    const auto& team = genomes[first + r];
    if (team.size() != muscles) {
      throw std::invalid_argument("open-loop evaluator: a team of " + std::to_string(team.size()) +
                                  " signals for " + std::to_string(muscles) + " muscles");
    }
    for (const coevolution::Genome* genome : team) {
      PeriodicSignal signal{setup_.period_s, *genome, 0.0};
      validate(signal, motor.min_rest_length_m, motor.max_rest_length_m);
      signals[r].push_back(std::move(signal));
    }
  }
  std::vector<sim::Vec3> start(count);
  for (std::size_t r = 0; r < count; ++r) start[r] = world.read(r).centre_of_mass_m;
  const auto steps = static_cast<long>(std::llround(setup_.episode_s / setup_.step_s));
  const auto control_every =
      std::max(1L, static_cast<long>(std::llround(setup_.control_period_s / setup_.step_s)));
  std::vector<double> targets(muscles);
  for (long i = 0; i < steps; ++i) {
    if (i % control_every == 0) {
      const double now = world.time_s();
      for (std::size_t r = 0; r < count; ++r) {
        for (std::size_t m = 0; m < muscles; ++m) targets[m] = signals[r][m].preferred_at(now);
        world.set_targets(r, targets);
      }
    }
    world.step();
  }
  std::vector<TeamOutcome> out(count);
  for (std::size_t r = 0; r < count; ++r) {
    const sim::RobotReading end = world.read(r);
    out[r].distance_m =
        std::hypot(end.centre_of_mass_m.x - start[r].x, end.centre_of_mass_m.y - start[r].y);
    out[r].infeasible = end.infeasible;
    out[r].score_m = end.infeasible ? 0.0 : out[r].distance_m;
    ++episodes_;
    if (end.infeasible) ++infeasible_;
  }
  return out;
}

coevolution::TeamEvaluator OpenLoopEvaluator::as_team_evaluator() {
  return [this](const std::vector<std::vector<const coevolution::Genome*>>& genomes) {
    std::vector<double> scores;
    for (const TeamOutcome& o : run(genomes)) scores.push_back(o.score_m);
    return scores;
  };
}

std::pair<std::size_t, std::size_t> OpenLoopEvaluator::take_counts() {
  const std::pair<std::size_t, std::size_t> since{episodes_ - counted_episodes_,
                                                  infeasible_ - counted_infeasible_};
  counted_episodes_ = episodes_;
  counted_infeasible_ = infeasible_;
  return since;
}

}  // namespace icosa::locomotion
