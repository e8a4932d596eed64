#pragma once

// What the three RIS experiments (Figures 6.3, 6.5, 6.6) share: the variants, the learning
// schedule, and how a run turns into curves and metrics.
//
// Variants (params.variants, any of):
//   G         global reward
//   L         local reward
//   D         difference reward from full information
//   D+RIS     difference reward that sees exactly the agent's RIS (discovered by Algorithm 4)
//   D-random  difference reward that sees a random fraction of the locations, resampled at
//             every decision; one run learns once per level of params.information_levels
// Curves of a run:
//   "information"  x = information fraction |visible| / |L|, y = converged G of the greedy
//                  policy (G, L and D at x = 1; D+RIS at its RIS fraction; D-random at each
//                  level's fraction): the figure itself
//   "learning"     x = episode, y = G of the greedy joint policy (not for D-random, which
//                  gives "learning_info_<percent>" per level)
// Metrics: final_G, information_fraction (the mean fraction the rewards actually saw), and
// per level for D-random (final_G_info_<percent>, ...).

#include <functional>
#include <random>
#include <string>
#include <vector>

#include "coordination/experiments/experiment_kind.hpp"
#include "coordination/rewards/reward_kind.hpp"
#include "sim/config/parameter_reader.hpp"

namespace icosa::coordination::stateless {

enum class InformationMode { full, ris, random };

struct RisVariant {
  std::string name;
  rewards::RewardKind reward = rewards::RewardKind::difference;
  InformationMode information = InformationMode::full;
};

// "G", "L", "D", "D+RIS" or "D-random" (ConfigError naming the field otherwise).
RisVariant parse_ris_variant(const sim::config::YamlField& field);

// What one learning run reports.
struct LearnOutcome {
  std::vector<double> episodes;  // where the greedy policy was evaluated
  std::vector<double> g;         // its G there
  double converged_g = 0.0;      // mean G over the last final_window of the evaluations
  double information_fraction = 1.0;
  double pois_observed = -1.0;  // converged POIs observed (POI domains), < 0 when not one
};

// The schedule every kind reads from params: episodes, eval_every, final_window.
struct LearningSchedule {
  int episodes = 1000;
  int eval_every = 50;
  double final_window = 0.2;  // fraction of the evaluations averaged as "converged"
  bool evaluate_now(int episode) const {
    return episode % eval_every == 0 || episode == episodes - 1;
  }
};

// Mean of the last `window` fraction of the values (at least one).
double tail_mean(const std::vector<double>& values, double window);

class RisExperiment : public experiments::ExperimentKind {
 public:
  std::vector<std::string> variants() const override;
  experiments::RunResult run(const experiments::RunContext& context) const override;
  std::vector<experiments::PlotSpec> plots() const override;

 protected:
  // Reads variants, information_levels, episodes, eval_every, final_window from params.
  // `figure` names the plots (e.g. "fig6_3").
  RisExperiment(sim::config::ParameterReader& params, std::string figure, std::string title);

  const LearningSchedule& schedule() const { return schedule_; }

  // One learning run; `level` is the visible fraction for InformationMode::random.
  virtual LearnOutcome learn(rewards::RewardKind reward, InformationMode information, double level,
                             std::mt19937_64& rng,
                             const std::function<void(double)>& progress) const = 0;
  // The x of D+RIS on the "information" curve: deterministic in params.
  virtual double ris_information_x() const = 0;
  // The x of a random level (e.g. round(level * |L|) / |L|).
  virtual double random_information_x(double level) const = 0;

 private:
  std::vector<RisVariant> variants_;
  std::vector<double> levels_;
  LearningSchedule schedule_;
  std::string figure_, title_;
};

}  // namespace icosa::coordination::stateless
