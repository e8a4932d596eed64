#include "coordination/locomotion/flop_roll/flop_roll_evaluator.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "coordination/locomotion/flop_roll/flop_roll_playback.hpp"

namespace icosa::coordination::locomotion::flop_roll {
std::array<std::vector<double>, 2> pooled_lengths_of(
    const std::vector<const coevolution::Genome*>& team) {
  std::array<std::vector<double>, 2> lengths;
  for (const coevolution::Genome* genome : team) {
    if (genome->size() != 2) {
      throw std::invalid_argument("flop-and-roll evaluator: a role's genome has " +
                                  std::to_string(genome->size()) +
                                  " genes, not 2 (equilateral, isosceles)");
    }
    lengths[0].push_back((*genome)[0]);
    lengths[1].push_back((*genome)[1]);
  }
  return lengths;
}

FlopRollEvaluator::FlopRollEvaluator(FlopRollSetup setup)
    : BatchWorldScorer(std::move(setup), "flop-and-roll evaluator") {}

std::vector<TeamOutcome> FlopRollEvaluator::play_teams(sim::world::World& world,
                                                       const TeamGenomes& genomes) {
  const std::size_t count = genomes.size();
  const sim::model::TensegrityModel& model = setup_.robot.model;
  std::vector<FlopRollRobot> robots(count);
  for (std::size_t t = 0; t < count; ++t) {
    const FlopRollPolicy policy{model.name, setup_.control_period_s, 0.0,
                                pooled_lengths_of(genomes[t]), setup_.actuated_muscles};
    check_policy_fits(policy, model);
    robots[t].policy = std::make_shared<PooledFlopPolicy>(model, policy.lengths);
    robots[t].actuated = actuated_mask(policy.actuated_muscles, model.muscles.size());
    const double angle = goal_angle_of(genomes[t], setup_.seed);
    const sim::geometry::Vec3 start = world.read(t).centre_of_mass_m;
    robots[t].route.waypoints.push_back(FlopRollWaypoint{
        sim::geometry::Vec3{start.x + setup_.goal_distance_m * std::cos(angle),
                            start.y + setup_.goal_distance_m * std::sin(angle), 0.0},
        std::nullopt});
  }
  const auto results = play_flop_roll(world, robots, std::lround(setup_.episode_s / setup_.step_s),
                                      setup_.control_period_s);
  std::vector<TeamOutcome> out;
  for (const auto& result : results) {
    out.push_back(result.outcome);
    const double work_kj = result.motor_work_j / 1000.0;
    // Only a gain is scaled: a loss scaled down would reward the work that made it.
    if (setup_.energy_budget_kj > 0.0 && work_kj > setup_.energy_budget_kj &&
        out.back().score_m > 0.0) {
      out.back().score_m *= setup_.energy_budget_kj / work_kj;
    }
  }
  return out;
}

}  // namespace icosa::coordination::locomotion::flop_roll
