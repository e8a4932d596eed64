#include "coordination/stateless/stochastic_experiment.hpp"

#include <algorithm>
#include <cmath>

#include "coordination/learners/sarsa.hpp"
#include "coordination/learners/tile_coder.hpp"
#include "coordination/rewards/poi_rewards.hpp"
#include "coordination/ris/poi_ris.hpp"
#include "coordination/stateless/poi_setup.hpp"
#include "coordination/stateless/ris_experiment.hpp"
#include "coordination/stateless/stateless_params.hpp"

namespace icosa::coordination::stateless {
namespace {

class StochasticExperiment : public RisExperiment {
 public:
  explicit StochasticExperiment(sim::config::ParameterReader& params)
      : RisExperiment(params, "fig6_6", "Stochastic multi-robot problem"),
        setup_(read_poi_setup(params)),
        agents_(read_count(params, "agents", 12, 1)),
        targets_per_axis_(read_count(params, "targets_per_axis", 6, 1)),
        speed_(params.get_positive("speed", 2.0)),
        decision_interval_(static_cast<int>(read_count(params, "decision_interval", 5, 1))),
        decisions_(static_cast<int>(read_count(params, "decisions", 6, 1))),
        motion_noise_(params.get_in_range("motion_noise", 0.2, 0.0, 1.0)),
        tiles_(static_cast<int>(read_count(params, "tiles", 11, 1))),
        tilings_(static_cast<int>(read_count(params, "tilings", 4, 1))),
        epsilon_decay_(params.get_in_range("epsilon_decay", 1.0, 0.0, 1.0)),
        eval_episodes_(static_cast<int>(read_count(params, "eval_episodes", 4, 1))),
        ris_(ris::make_poi_ris(setup_.field, setup_.grid,
                               {rewards::RewardKind::difference,
                                static_cast<int>(read_count(params, "ris_samples", 3, 1))})) {
    sarsa_.alpha = params.get_in_range("alpha", 0.1, 0.0, 1.0);
    sarsa_.gamma = params.get_in_range("gamma", 0.9, 0.0, 1.0);
    sarsa_.epsilon = params.get_in_range("epsilon", 0.1, 0.0, 1.0);
    if (targets_per_axis_ * targets_per_axis_ > learners::LinearSarsa::kMaxActions) {
      params.field("targets_per_axis").fail("at most 8 (64 candidate locations)");
    }
    if (!(sarsa_.alpha > 0.0)) params.field("alpha").fail("must be positive");
    const domains::CellGrid coarse(setup_.grid.width(), setup_.grid.height(),
                                   std::max(setup_.grid.width(), setup_.grid.height()) /
                                       static_cast<double>(targets_per_axis_));
    for (std::size_t c = 0; c < coarse.size(); ++c) targets_.push_back(coarse.centre(c));
  }

 protected:
  LearnOutcome learn(rewards::RewardKind reward, InformationMode information, double level,
                     std::mt19937_64& rng,
                     const std::function<void(double)>& progress) const override {
    const learners::TileCoder coder({{0.0, setup_.grid.width()}, {0.0, setup_.grid.height()}},
                                    tiles_, tilings_);
    std::vector<learners::LinearSarsa> agents(
        agents_,
        learners::LinearSarsa(coder.feature_count(), static_cast<int>(targets_.size()), sarsa_));
    // Fixed evaluation start states, the same for every evaluation of this run.
    std::vector<std::vector<domains::Vec2>> eval_starts(static_cast<std::size_t>(eval_episodes_));
    for (auto& start : eval_starts) start = random_positions(rng);
    LearnOutcome outcome;
    std::vector<double> observed;
    Tally tally;
    double epsilon = sarsa_.epsilon;
    for (int episode = 0; episode < schedule().episodes; ++episode) {
      play(agents, coder, random_positions(rng), reward, information, level, true, rng, tally);
      epsilon *= epsilon_decay_;
      for (auto& agent : agents) agent.set_epsilon(epsilon);
      if (schedule().evaluate_now(episode)) {
        double g = 0.0, seen = 0.0;
        Tally ignored;
        std::mt19937_64 eval_rng(0x5eed + static_cast<std::uint64_t>(episode));
        for (const auto& start : eval_starts) {
          const auto [mean_g, pois] =
              play(agents, coder, start, reward, information, level, false, eval_rng, ignored);
          g += mean_g / static_cast<double>(eval_starts.size());
          seen += pois / static_cast<double>(eval_starts.size());
        }
        outcome.episodes.push_back(episode);
        outcome.g.push_back(g);
        observed.push_back(seen);
        progress(static_cast<double>(episode + 1) / schedule().episodes);
      }
    }
    outcome.converged_g = tail_mean(outcome.g, schedule().final_window);
    outcome.pois_observed = tail_mean(observed, schedule().final_window);
    outcome.information_fraction =
        tally.count == 0 ? 1.0 : tally.fraction_sum / static_cast<double>(tally.count);
    return outcome;
  }

  double ris_information_x() const override { return mean_ris_fraction_at_pois(setup_, ris_); }
  double random_information_x(double level) const override {
    return random_cell_fraction(setup_, level);
  }

 private:
  struct Tally {
    double fraction_sum = 0.0;
    long count = 0;
  };

  std::vector<domains::Vec2> random_positions(std::mt19937_64& rng) const {
    std::uniform_real_distribution<double> ux(0.0, setup_.grid.width());
    std::uniform_real_distribution<double> uy(0.0, setup_.grid.height());
    std::vector<domains::Vec2> positions(agents_);
    for (domains::Vec2& p : positions) p = {ux(rng), uy(rng)};
    return positions;
  }

  void roll(std::vector<domains::Vec2>& positions, const std::vector<int>& actions,
            std::mt19937_64& rng) const {
    std::normal_distribution<double> heading_noise(0.0, motion_noise_);
    std::uniform_real_distribution<double> length(1.0 - motion_noise_, 1.0 + motion_noise_);
    for (std::size_t i = 0; i < positions.size(); ++i) {
      const domains::Vec2 to = targets_[static_cast<std::size_t>(actions[i])] - positions[i];
      const double gap = norm(to);
      if (gap < 1e-9) continue;
      const double step = std::min(gap, speed_ * length(rng));
      const double heading = std::atan2(to.y, to.x) + heading_noise(rng);
      positions[i] = positions[i] + domains::Vec2{std::cos(heading), std::sin(heading)} * step;
      positions[i] = {std::clamp(positions[i].x, 0.0, setup_.grid.width()),
                      std::clamp(positions[i].y, 0.0, setup_.grid.height())};
    }
  }

  double reward_of(const std::vector<domains::Vec2>& positions, std::size_t i,
                   rewards::RewardKind reward, InformationMode information, double level, double g,
                   std::mt19937_64& rng, Tally& tally) const {
    const domains::PoiField& field = setup_.field;
    ++tally.count;
    switch (information) {
      case InformationMode::full:
        tally.fraction_sum += 1.0;
        return reward == rewards::RewardKind::global ? g : poi_reward(field, reward, positions, i);
      case InformationMode::ris: {
        const rewards::InformationMask& mask = ris_.of(setup_.grid.cell_of(positions[i]));
        tally.fraction_sum += mask.fraction();
        return difference_reward_partial(field, positions, i, setup_.grid, mask);
      }
      case InformationMode::random: {
        const rewards::InformationMask mask =
            rewards::InformationMask::random(setup_.grid.size(), level, rng);
        tally.fraction_sum += mask.fraction();
        return difference_reward_partial(field, positions, i, setup_.grid, mask);
      }
    }
    return 0.0;
  }

  // One episode; learns when `learning`, else acts greedily. Returns the mean G over the
  // decision times and the POIs observed at the end.
  std::pair<double, double> play(std::vector<learners::LinearSarsa>& agents,
                                 const learners::TileCoder& coder,
                                 std::vector<domains::Vec2> positions, rewards::RewardKind reward,
                                 InformationMode information, double level, bool learning,
                                 std::mt19937_64& rng, Tally& tally) const {
    const std::size_t n = agents.size();
    std::vector<std::vector<std::uint32_t>> features(n), next(n);
    std::vector<int> actions(n), next_actions(n);
    auto observe = [&](std::vector<std::vector<std::uint32_t>>& out) {
      for (std::size_t i = 0; i < n; ++i) {
        const double state[2] = {positions[i].x, positions[i].y};
        coder.active_features(state, out[i]);
      }
    };
    auto pick = [&](const std::vector<std::vector<std::uint32_t>>& f, std::vector<int>& out) {
      for (std::size_t i = 0; i < n; ++i) {
        out[i] = learning ? agents[i].choose(f[i], rng) : agents[i].greedy(f[i]);
      }
    };
    observe(features);
    pick(features, actions);
    double g_sum = 0.0;
    for (int decision = 0; decision < decisions_; ++decision) {
      for (int step = 0; step < decision_interval_; ++step) roll(positions, actions, rng);
      const double g = setup_.field.global_reward(positions);
      g_sum += g;
      const bool last = decision + 1 == decisions_;
      if (!last) {
        observe(next);
        pick(next, next_actions);
      }
      if (learning) {
        for (std::size_t i = 0; i < n; ++i) {
          const double r = reward_of(positions, i, reward, information, level, g, rng, tally);
          if (last) {
            agents[i].update_terminal(features[i], actions[i], r);
          } else {
            agents[i].update(features[i], actions[i], r, next[i], next_actions[i]);
          }
        }
      }
      if (!last) {
        std::swap(features, next);
        std::swap(actions, next_actions);
      }
    }
    return {g_sum / decisions_, static_cast<double>(setup_.field.pois_observed(positions))};
  }

  PoiSetup setup_;
  std::size_t agents_;
  std::size_t targets_per_axis_;
  double speed_;
  int decision_interval_;
  int decisions_;
  double motion_noise_;
  int tiles_;
  int tilings_;
  double epsilon_decay_;
  int eval_episodes_;
  learners::SarsaParams sarsa_;
  std::vector<domains::Vec2> targets_;
  ris::RisTable ris_;
};

}  // namespace

std::unique_ptr<experiments::ExperimentKind> make_stochastic_experiment(
    const sim::config::YamlField& params) {
  return read_experiment<StochasticExperiment>(params);
}

}  // namespace icosa::coordination::stateless
