#include "coordination/locomotion/openloop/openloop_evaluator.hpp"

#include <cmath>
#include <stdexcept>

#include "coordination/locomotion/openloop/openloop_playback.hpp"
#include "coordination/locomotion/openloop/periodic_signal.hpp"
#include "sim/world/world.hpp"

namespace icosa::coordination::locomotion::openloop {

OpenLoopEvaluator::OpenLoopEvaluator(OpenLoopSetup setup)
    : BatchWorldScorer(std::move(setup), "open-loop evaluator") {}

std::vector<TeamOutcome> OpenLoopEvaluator::play_teams(sim::world::World& world,
                                                       const TeamGenomes& genomes) {
  const std::size_t count = genomes.size();
  const sim::model::MotorSpec& motor = setup_.robot.model.motor;
  const std::size_t muscles = setup_.robot.model.muscles.size();
  std::vector<OpenLoopPlayer> players;
  players.reserve(count);
  for (std::size_t r = 0; r < count; ++r) {
    const auto& team = genomes[r];
    if (team.size() != muscles) {
      throw std::invalid_argument("open-loop evaluator: a team of " + std::to_string(team.size()) +
                                  " signals for " + std::to_string(muscles) + " muscles");
    }
    std::vector<PeriodicSignal> signals;
    for (const coevolution::Genome* genome : team) {
      PeriodicSignal signal{setup_.period_s, *genome, 0.0};
      validate(signal, motor.min_rest_length_m, motor.max_rest_length_m);
      signals.push_back(std::move(signal));
    }
    players.emplace_back(std::move(signals), setup_.control_period_s);
  }
  return play_open_loop(world, players,
                        static_cast<long>(std::llround(setup_.episode_s / setup_.step_s)));
}

}  // namespace icosa::coordination::locomotion::openloop
