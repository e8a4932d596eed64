#include "coordination/stateless/bar_experiment.hpp"

#include <cmath>

#include "coordination/domains/bar_problem.hpp"
#include "coordination/rewards/bar_rewards.hpp"
#include "coordination/ris/bar_ris.hpp"
#include "coordination/stateless/action_value_learner.hpp"
#include "coordination/stateless/ris_experiment.hpp"
#include "coordination/stateless/stateless_params.hpp"

namespace icosa::coordination::stateless {
namespace {

class BarExperiment : public RisExperiment {
 public:
  explicit BarExperiment(sim::config::ParameterReader& params)
      : RisExperiment(params, "fig6_3", "Bar problem"),
        agents_(read_count(params, "agents", 100, 1)),
        bar_(params.get_positive("capacity", 4.0), read_count(params, "days", 7, 1)),
        learner_(read_action_value_params(params)),
        epsilon_decay_(params.get_in_range("epsilon_decay", 1.0, 0.0, 1.0)),
        ris_(ris::make_bar_ris(bar_, rewards::RewardKind::difference)) {
    ris_.discover_all();
  }

 protected:
  LearnOutcome learn(rewards::RewardKind reward, InformationMode information, double level,
                     std::mt19937_64& rng,
                     const std::function<void(double)>& progress) const override {
    std::vector<ActionValueLearner> agents(agents_, ActionValueLearner(bar_.days(), learner_));
    std::vector<int> choices(agents_);
    LearnOutcome outcome;
    double fraction_sum = 0.0;
    long fraction_count = 0;
    double epsilon = learner_.epsilon;
    const rewards::InformationMask all(bar_.days(), true);
    for (int episode = 0; episode < schedule().episodes; ++episode) {
      for (std::size_t i = 0; i < agents_; ++i)
        choices[i] = static_cast<int>(agents[i].choose(rng));
      const std::vector<int> counts = bar_.attendance(choices);
      const double g = bar_.global_reward(counts);
      for (std::size_t i = 0; i < agents_; ++i) {
        double r = 0.0;
        const int day = choices[i];
        switch (information) {
          case InformationMode::full:
            r = reward == rewards::RewardKind::global ? g
                : reward == rewards::RewardKind::local
                    ? rewards::bar_local_reward(bar_, counts, day)
                    : rewards::bar_difference_reward(bar_, counts, day);
            fraction_sum += 1.0;
            break;
          case InformationMode::ris: {
            const rewards::InformationMask& mask = ris_.of(static_cast<std::size_t>(day));
            r = bar_difference_partial(bar_, choices, i, mask);
            fraction_sum += mask.fraction();
            break;
          }
          case InformationMode::random: {
            const rewards::InformationMask mask =
                rewards::InformationMask::random(bar_.days(), level, rng);
            r = bar_difference_partial(bar_, choices, i, mask);
            fraction_sum += mask.fraction();
            break;
          }
        }
        ++fraction_count;
        agents[i].update(static_cast<std::size_t>(day), r);
      }
      epsilon *= epsilon_decay_;
      for (auto& agent : agents) agent.set_epsilon(epsilon);
      if (schedule().evaluate_now(episode)) {
        std::vector<int> greedy(agents_);
        for (std::size_t i = 0; i < agents_; ++i)
          greedy[i] = static_cast<int>(agents[i].greedy(rng));
        outcome.episodes.push_back(episode);
        outcome.g.push_back(bar_.global_reward_of_choices(greedy));
        progress(static_cast<double>(episode + 1) / schedule().episodes);
      }
    }
    outcome.converged_g = tail_mean(outcome.g, schedule().final_window);
    outcome.information_fraction = fraction_sum / static_cast<double>(fraction_count);
    return outcome;
  }

  double ris_information_x() const override {
    double sum = 0.0;
    for (std::size_t d = 0; d < bar_.days(); ++d) sum += ris_.of(d).fraction();
    return sum / static_cast<double>(bar_.days());
  }

  double random_information_x(double level) const override {
    const double days = static_cast<double>(bar_.days());
    return std::round(level * days) / days;
  }

 private:
  std::size_t agents_;
  domains::BarProblem bar_;
  ActionValueParams learner_;
  double epsilon_decay_;
  ris::RisTable ris_;
};

}  // namespace

std::unique_ptr<experiments::ExperimentKind> make_bar_experiment(
    const sim::config::YamlField& params) {
  return read_experiment<BarExperiment>(params);
}

}  // namespace icosa::coordination::stateless
