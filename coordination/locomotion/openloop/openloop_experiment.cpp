#include "coordination/locomotion/openloop/openloop_experiment.hpp"

#include <memory>

#include "coordination/locomotion/openloop/openloop_policy.hpp"

namespace icosa::coordination::locomotion::openloop {
OpenLoopExperiment load_openloop_experiment(const std::filesystem::path& file) {
  sim::config::ParameterReader root(sim::config::YamlField::load_file(file));
  root.fields().expect_map();
  const auto complexity =
      static_cast<std::size_t>(root.get_at_least<std::int64_t>("complexity", 5, 1));
  OpenLoopExperiment e;
  static_cast<LearningExperiment&>(e) =
      read_learning_experiment(file, root, "openloop_roll", complexity);
  e.complexity = complexity;
  e.period_s = root.get_positive("period_s", e.period_s);
  root.reject_unread("this experiment");
  return e;
}

OpenLoopSetup openloop_setup_of(const OpenLoopExperiment& e) {
  OpenLoopSetup setup;
  static_cast<BatchEpisodeSetup&>(setup) = batch_setup_of(e);
  setup.period_s = e.period_s;
  return setup;
}

LearningReport run_openloop_experiment(const OpenLoopExperiment& e,
                                       const LearningOptions& options) {
  const auto write_policy = [&e](const std::vector<coevolution::Genome>& team, double score) {
    OpenLoopPolicy policy;
    policy.model = e.model;
    policy.period_s = e.period_s;
    policy.control_period_s = e.control_period_s;
    policy.episode_score_m = score;
    for (const auto& genome : team) {
      policy.signals.push_back(PeriodicSignal{e.period_s, genome, 0.0});
    }
    return policy_text(policy);
  };
  return run_learning_on(
      e, [&e] { return std::make_unique<OpenLoopEvaluator>(openloop_setup_of(e)); }, write_policy,
      "distance in one episode (m)", options);
}

}  // namespace icosa::coordination::locomotion::openloop
