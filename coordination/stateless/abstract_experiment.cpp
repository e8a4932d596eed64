#include "coordination/stateless/abstract_experiment.hpp"

#include <cmath>

#include "coordination/rewards/poi_rewards.hpp"
#include "coordination/ris/poi_ris.hpp"
#include "coordination/stateless/action_value_learner.hpp"
#include "coordination/stateless/poi_setup.hpp"
#include "coordination/stateless/ris_experiment.hpp"
#include "coordination/stateless/stateless_params.hpp"

namespace icosa::coordination::stateless {
namespace {

class AbstractExperiment : public RisExperiment {
 public:
  explicit AbstractExperiment(sim::config::ParameterReader& params)
      : RisExperiment(params, "fig6_5", "Abstract multi-robot problem"),
        setup_(read_poi_setup(params)),
        agents_(read_count(params, "agents", 12, 1)),
        learner_(read_action_value_params(params)),
        epsilon_decay_(params.get_in_range("epsilon_decay", 1.0, 0.0, 1.0)),
        ris_(ris::make_poi_ris(setup_.field, setup_.grid)) {}

 protected:
  LearnOutcome learn(rewards::RewardKind reward, InformationMode information, double level,
                     std::mt19937_64& rng,
                     const std::function<void(double)>& progress) const override {
    const domains::PoiField& field = setup_.field;
    const domains::CellGrid& grid = setup_.grid;
    std::vector<ActionValueLearner> agents(agents_, ActionValueLearner(grid.size(), learner_));
    std::vector<std::size_t> actions(agents_);
    std::vector<domains::Vec2> positions(agents_);
    LearnOutcome outcome;
    std::vector<double> observed;
    double fraction_sum = 0.0;
    long fraction_count = 0;
    double epsilon = learner_.epsilon;
    for (int episode = 0; episode < schedule().episodes; ++episode) {
      for (std::size_t i = 0; i < agents_; ++i) {
        actions[i] = agents[i].choose(rng);
        positions[i] = grid.centre(actions[i]);
      }
      const double g = reward == rewards::RewardKind::global ? field.global_reward(positions) : 0.0;
      for (std::size_t i = 0; i < agents_; ++i) {
        double r = 0.0;
        switch (information) {
          case InformationMode::full:
            r = reward == rewards::RewardKind::global ? g : poi_reward(field, reward, positions, i);
            fraction_sum += 1.0;
            break;
          case InformationMode::ris: {
            const rewards::InformationMask& mask = ris_.of(actions[i]);
            r = difference_reward_partial(field, positions, i, grid, mask);
            fraction_sum += mask.fraction();
            break;
          }
          case InformationMode::random: {
            const rewards::InformationMask mask =
                rewards::InformationMask::random(grid.size(), level, rng);
            r = difference_reward_partial(field, positions, i, grid, mask);
            fraction_sum += mask.fraction();
            break;
          }
        }
        ++fraction_count;
        agents[i].update(actions[i], r);
      }
      epsilon *= epsilon_decay_;
      for (auto& agent : agents) agent.set_epsilon(epsilon);
      if (schedule().evaluate_now(episode)) {
        std::vector<domains::Vec2> greedy(agents_);
        for (std::size_t i = 0; i < agents_; ++i) greedy[i] = grid.centre(agents[i].greedy(rng));
        outcome.episodes.push_back(episode);
        outcome.g.push_back(field.global_reward(greedy));
        observed.push_back(static_cast<double>(field.pois_observed(greedy)));
        progress(static_cast<double>(episode + 1) / schedule().episodes);
      }
    }
    outcome.converged_g = tail_mean(outcome.g, schedule().final_window);
    outcome.pois_observed = tail_mean(observed, schedule().final_window);
    outcome.information_fraction = fraction_sum / static_cast<double>(fraction_count);
    return outcome;
  }

  double ris_information_x() const override { return mean_ris_fraction_at_pois(setup_, ris_); }
  double random_information_x(double level) const override {
    return random_cell_fraction(setup_, level);
  }

 private:
  PoiSetup setup_;
  std::size_t agents_;
  ActionValueParams learner_;
  double epsilon_decay_;
  ris::RisTable ris_;
};

}  // namespace

std::unique_ptr<experiments::ExperimentKind> make_abstract_experiment(
    const sim::config::YamlField& params) {
  return read_experiment<AbstractExperiment>(params);
}

}  // namespace icosa::coordination::stateless
