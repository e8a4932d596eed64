#pragma once

#include <memory>
#include <vector>

#include "coordination/locomotion/batch_world_scorer.hpp"
#include "coordination/locomotion/flop_roll/flop_roll_policy.hpp"
#include "coordination/locomotion/flop_roll/pooled_flop_policy.hpp"
#include "coordination/locomotion/team_draws.hpp"

// Scores teams of pooled flop policies (dissertation 5.3) on the Simbody world: agent m's
// genome is role m's preferred rest length on the canonical equilateral and isosceles states
// (2 genes), and a team's score is the distance its robot gains toward a goal in one episode
// (0 when the episode turns infeasible), scaled down when its motor work is over an energy budget.
// Each episode's goal lies goal_distance_m away in a direction the team draws (goal_angle_of,
// team_draws.hpp).
namespace icosa::coordination::locomotion::flop_roll {

struct FlopRollSetup : BatchEpisodeSetup {
  double goal_distance_m = 100.0;             // far enough that no episode reaches it
  std::vector<std::size_t> actuated_muscles;  // empty: all (see FlopRollPolicy)
  // > 0: an energy budget per episode, kJ of the motors' work (an energy-aware learner, a
  // constrained score): within it the score is the gain, over it a gain times budget / work
  // (a loss stays as it is), so an over-budget team is scored by its metres per kJ. An
  // infeasible team still scores 0, below every team that gains.
  double energy_budget_kj = 0.0;
};

class FlopRollEvaluator final : public BatchWorldScorer<FlopRollSetup> {
 public:
  explicit FlopRollEvaluator(FlopRollSetup setup);

 protected:
  std::vector<TeamOutcome> play_teams(sim::world::World& world,
                                      const TeamGenomes& genomes) override;
};

// The pooled policy a team stands for.
std::array<std::vector<double>, 2> pooled_lengths_of(
    const std::vector<const coevolution::Genome*>& team);

}  // namespace icosa::coordination::locomotion::flop_roll
