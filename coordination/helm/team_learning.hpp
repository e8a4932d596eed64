#pragma once

// One statistical run of HELM or the flat learner in the rolling-robot POI domain.
//
// Learning: every robot has its own linear SARSA(0) learner (independent learners). An
// episode is `steps` steps; at each step every robot observes its state, picks an
// epsilon-greedy action, all robots move, and each learner is updated with its reward:
//   flat  state = the 8-variable quadrant state; reward G, L or D over all POIs
//         (coordination/rewards: eq. 6.1, local_reward, difference_reward).
//   HELM  task = the POI with the highest max_a Q(s_p, a) over the per-task states s_p;
//         action epsilon-greedy on that task's state; reward = the task-specific G_p, L_p
//         or D_p of the chosen POI (poi_observation, poi_local_reward,
//         poi_difference_reward); the SARSA target bootstraps on the successor state of
//         the same task (the low-level MDP M' of that POI) and the next action taken.
// The last step of an episode is terminal. Epsilon decays geometrically from `epsilon` at
// the first episode to `epsilon_final` at the last.
//
// Curves: every `eval_every` learning episodes (and once before learning) one greedy
// evaluation episode (epsilon 0, no update, the same start state every time within a run)
// gives the score (sum over the steps of G) and the POIs observed at its end. Final metrics
// are the means over `final_evals` greedy episodes from different start states after
// learning.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coordination/helm/abstract_poi_domain.hpp"
#include "coordination/helm/flat_policy.hpp"
#include "coordination/helm/helm_policy.hpp"
#include "coordination/helm/team_learner.hpp"
#include "coordination/learners/sarsa.hpp"
#include "coordination/rewards/reward_kind.hpp"

namespace icosa::coordination::helm {

enum class TeamMethod { helm, flat };

struct TeamVariant {
  TeamMethod method = TeamMethod::helm;
  rewards::RewardKind reward = rewards::RewardKind::difference;
};
// "helm-D", "flat-G", ... (method helm|flat, reward G|L|D); std::invalid_argument otherwise.
TeamVariant team_variant_from_string(const std::string& name);
std::string to_string(TeamVariant variant);

struct TeamLearningParams {
  int episodes = 1500;
  int eval_every = 25;
  int final_evals = 5;
  learners::SarsaParams sarsa{0.1, 0.95, 0.1, 0.0};
  double epsilon_final = 0.01;
  // Step sizes per method when set (else sarsa.alpha): HELM has 4 active features per
  // state, the flat learner 32, so they want different alpha for a similar step per feature.
  std::optional<double> helm_alpha, flat_alpha;
};

struct TeamLearningOutput {
  std::vector<double> episodes;  // x of the curves: learning episodes done
  std::vector<double> score;
  std::vector<double> pois_observed;
  double final_score = 0.0;
  double final_pois_observed = 0.0;
  double final_redundant_robots = 0.0;
  // The first evaluation whose 3-point running mean of the score reaches 90 % of the final
  // score (learning episodes done; the last x when it never does).
  double convergence_episode = 0.0;
  std::optional<HelmPolicy> helm;
  std::optional<FlatPolicy> flat;
  std::uint64_t agent_steps = 0;  // learning and evaluation steps times robots
};

// The state scalings a spec implies (distance_max = diagonal, density radius, ...).
TaskStateSpec task_state_spec(const AbstractPoiSpec& spec);
QuadrantStateSpec quadrant_state_spec(const AbstractPoiSpec& spec);

// The learning team of one variant: its policy in the learner of its method
// (helm_learning.hpp, flat_learning.hpp). episode() runs one episode on `domain`, learning
// when `learn`.
class LearningTeam {
 public:
  LearningTeam(const AbstractPoiSpec& spec, TeamVariant variant, learners::SarsaParams params);
  EpisodeStats episode(AbstractPoiDomain& domain, std::mt19937_64& rng, bool learn);
  void set_epsilon(double epsilon);
  TeamVariant variant() const { return variant_; }
  HelmPolicy* helm() { return helm_; }  // nullptr for the flat learner
  FlatPolicy* flat() { return flat_; }  // nullptr for HELM

 private:
  TeamVariant variant_;
  std::unique_ptr<TeamLearner> learner_;
  HelmPolicy* helm_ = nullptr;  // in learner_
  FlatPolicy* flat_ = nullptr;
};

// One learning run. The POIs come from layout_seed (the experiment runner gives every
// variant of one run index the same one: paired comparisons); without it, from seed.
TeamLearningOutput run_team_learning(
    const AbstractPoiSpec& spec, const TeamLearningParams& learning, TeamVariant variant,
    std::uint64_t seed, const std::function<void(double)>& progress = [](double) {},
    std::optional<std::uint64_t> layout_seed = std::nullopt);

}  // namespace icosa::coordination::helm
