#include "coordination/locomotion/flop_roll/flop_roll_experiment.hpp"

#include <memory>

namespace icosa::coordination::locomotion::flop_roll {

FlopRollExperiment load_flop_roll_experiment(const std::filesystem::path& file) {
  sim::config::ParameterReader root(sim::config::YamlField::load_file(file));
  FlopRollExperiment e;
  static_cast<LearningExperiment&>(e) = read_learning_experiment(file, root, "flop_roll", 2);
  e.goal_distance_m = root.get_positive("goal_distance_m", e.goal_distance_m);
  if (const auto actuated = root.get_field("actuated_muscles", "a list of muscle indices");
      actuated.defined()) {
    e.actuated_muscles = read_actuated_muscles(actuated, e.robot.muscles.size());
  }
  e.energy_budget_kj = root.get_at_least("energy_budget_kj", e.energy_budget_kj, 0.0);
  root.reject_unread("this experiment");
  return e;
}

FlopRollSetup flop_roll_setup_of(const FlopRollExperiment& e) {
  FlopRollSetup setup;
  static_cast<BatchEpisodeSetup&>(setup) = batch_setup_of(e);
  setup.goal_distance_m = e.goal_distance_m;
  setup.actuated_muscles = e.actuated_muscles;
  setup.energy_budget_kj = e.energy_budget_kj;
  return setup;
}

LearningReport run_flop_roll_experiment(const FlopRollExperiment& e,
                                        const LearningOptions& options) {
  const auto write_policy = [&e](const std::vector<coevolution::Genome>& team, double score) {
    std::vector<const coevolution::Genome*> pointers;
    for (const auto& genome : team) pointers.push_back(&genome);
    return policy_text(FlopRollPolicy{e.model, e.control_period_s, score,
                                      pooled_lengths_of(pointers), e.actuated_muscles});
  };
  return run_learning_on(
      e, [&e] { return std::make_unique<FlopRollEvaluator>(flop_roll_setup_of(e)); }, write_policy,
      e.energy_budget_kj > 0.0
          ? "distance gained toward the goal in one episode, scaled by energy budget / motor "
            "work when over it (m)"
          : "distance gained toward the goal in one episode (m)",
      options);
}

}  // namespace icosa::coordination::locomotion::flop_roll
