#include "coordination/helm/team_learning.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "coordination/experiments/run_seed.hpp"
#include "coordination/helm/flat_learning.hpp"
#include "coordination/helm/helm_learning.hpp"

namespace icosa::coordination::helm {

TeamVariant team_variant_from_string(const std::string& name) {
  const auto dash = name.find('-');
  if (dash == std::string::npos) {
    throw std::invalid_argument("unknown variant '" + name +
                                "': use helm-D, helm-G, helm-L, flat-D, flat-G or flat-L");
  }
  const std::string method = name.substr(0, dash);
  TeamVariant v;
  if (method == "helm") {
    v.method = TeamMethod::helm;
  } else if (method == "flat") {
    v.method = TeamMethod::flat;
  } else {
    throw std::invalid_argument("unknown variant '" + name + "': the method is helm or flat");
  }
  try {
    v.reward = rewards::reward_kind_from_string(name.substr(dash + 1));
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument("unknown variant '" + name + "': the reward is G, L or D");
  }
  return v;
}

std::string to_string(TeamVariant variant) {
  return std::string(variant.method == TeamMethod::helm ? "helm-" : "flat-") +
         to_string(variant.reward);
}

TaskStateSpec task_state_spec(const AbstractPoiSpec& spec) {
  return TaskStateSpec{spec.diagonal(), spec.density_radius, 4.0};
}

QuadrantStateSpec quadrant_state_spec(const AbstractPoiSpec& spec) {
  const double half_diagonal = spec.diagonal() / 2.0;
  const double others = std::max<double>(1.0, static_cast<double>(spec.robots) - 1.0);
  // Every POI has value 1 in the layouts (poi_layout.hpp).
  return QuadrantStateSpec{std::max<double>(1.0, static_cast<double>(spec.pois)) / half_diagonal,
                           others / half_diagonal, 1.0};
}

LearningTeam::LearningTeam(const AbstractPoiSpec& spec, TeamVariant variant,
                           learners::SarsaParams params)
    : variant_(variant) {
  if (variant.method == TeamMethod::helm) {
    auto helm =
        std::make_unique<HelmTeamLearner>(HelmPolicy(task_state_spec(spec), spec.robots, params),
                                          variant.reward, spec.robots, spec.pois);
    helm_ = &helm->policy();
    learner_ = std::move(helm);
  } else {
    auto flat = std::make_unique<FlatTeamLearner>(
        FlatPolicy(quadrant_state_spec(spec), spec.robots, params), variant.reward, spec.robots);
    flat_ = &flat->policy();
    learner_ = std::move(flat);
  }
}

void LearningTeam::set_epsilon(double epsilon) { learner_->set_epsilon(epsilon); }

EpisodeStats LearningTeam::episode(AbstractPoiDomain& domain, std::mt19937_64& rng, bool learn) {
  // Both learners end the same way: the counts of the final positions.
  EpisodeStats stats = run_team_episode(domain, *learner_, rng, learn);
  stats.pois_observed = domain.pois_observed();
  stats.redundant_robots = domain.redundant_robots();
  return stats;
}

namespace {

learners::SarsaParams sarsa_of(const TeamLearningParams& learning, TeamVariant variant) {
  learners::SarsaParams sarsa = learning.sarsa;
  if (variant.method == TeamMethod::helm && learning.helm_alpha) sarsa.alpha = *learning.helm_alpha;
  if (variant.method == TeamMethod::flat && learning.flat_alpha) sarsa.alpha = *learning.flat_alpha;
  return sarsa;
}

// Epsilon of learning episode e: geometric from epsilon to epsilon_final (linear to 0 when
// either is 0).
double epsilon_of(const TeamLearningParams& learning, int e) {
  const double eps0 = learning.sarsa.epsilon;
  const double eps1 = std::min(learning.epsilon_final, eps0);
  const double fraction =
      learning.episodes > 1 ? static_cast<double>(e) / (learning.episodes - 1) : 1.0;
  return eps0 > 0.0 && eps1 > 0.0 ? eps0 * std::pow(eps1 / eps0, fraction)
                                  : eps0 * (1.0 - fraction);
}

// The first evaluation whose 3-point running mean reaches 90 % of the final score.
double convergence_episode_of(const TeamLearningOutput& out) {
  for (std::size_t k = 0; k < out.score.size(); ++k) {
    const std::size_t from = k >= 2 ? k - 2 : 0;
    double mean = 0.0;
    for (std::size_t j = from; j <= k; ++j) mean += out.score[j];
    mean /= static_cast<double>(k - from + 1);
    if (mean >= 0.9 * out.final_score) return out.episodes[k];
  }
  return out.episodes.back();
}

// One run's learning and its greedy evaluations (the curves and the final metrics).
class TeamLearningRun {
 public:
  TeamLearningRun(const AbstractPoiSpec& spec, TeamVariant variant,
                  const TeamLearningParams& learning, std::uint64_t seed, std::uint64_t layout_seed)
      : domain_(spec, make_abstract_pois(spec, layout_seed)),
        team_(spec, variant, sarsa_of(learning, variant)),
        learn_rng_(experiments::splitmix64(seed)),
        eval_seed_(experiments::splitmix64(seed ^ 0x6576616cull)),
        steps_per_episode_(static_cast<std::uint64_t>(spec.steps) *
                           static_cast<std::uint64_t>(spec.robots)) {}

  void learn(double epsilon) {
    team_.set_epsilon(epsilon);
    team_.episode(domain_, learn_rng_, true);
    out_.agent_steps += steps_per_episode_;
  }
  // A point of the curves: the greedy episode from the run's evaluation start.
  void record(int episodes_done) {
    const EpisodeStats stats = evaluate(eval_seed_);
    out_.episodes.push_back(episodes_done);
    out_.score.push_back(stats.score);
    out_.pois_observed.push_back(static_cast<double>(stats.pois_observed));
  }
  // The final metrics: means over `evals` greedy episodes from different starts.
  void final_evaluation(int evals) {
    for (int k = 0; k < evals; ++k) {
      const EpisodeStats stats =
          evaluate(experiments::splitmix64(eval_seed_ + 1 + static_cast<std::uint64_t>(k)));
      out_.final_score += stats.score / evals;
      out_.final_pois_observed += static_cast<double>(stats.pois_observed) / evals;
      out_.final_redundant_robots += static_cast<double>(stats.redundant_robots) / evals;
    }
    out_.convergence_episode = convergence_episode_of(out_);
  }
  TeamLearningOutput finish() {
    if (HelmPolicy* helm = team_.helm()) out_.helm = std::move(*helm);
    if (FlatPolicy* flat = team_.flat()) out_.flat = std::move(*flat);
    return std::move(out_);
  }

 private:
  EpisodeStats evaluate(std::uint64_t seed) {
    team_.set_epsilon(0.0);
    std::mt19937_64 rng(seed);
    const EpisodeStats stats = team_.episode(domain_, rng, false);
    out_.agent_steps += steps_per_episode_;
    return stats;
  }

  AbstractPoiDomain domain_;
  LearningTeam team_;
  std::mt19937_64 learn_rng_;
  std::uint64_t eval_seed_;
  std::uint64_t steps_per_episode_;
  TeamLearningOutput out_;
};

}  // namespace

TeamLearningOutput run_team_learning(const AbstractPoiSpec& spec,
                                     const TeamLearningParams& learning, TeamVariant variant,
                                     std::uint64_t seed,
                                     const std::function<void(double)>& progress,
                                     std::optional<std::uint64_t> layout_seed) {
  if (learning.episodes < 1 || learning.eval_every < 1 || learning.final_evals < 1) {
    throw std::invalid_argument("rolling learning: episodes, eval_every, final_evals must be >= 1");
  }
  TeamLearningRun run(spec, variant, learning, seed,
                      layout_seed ? *layout_seed : experiments::splitmix64(seed ^ 0x706f6973ull));
  run.record(0);
  for (int e = 0; e < learning.episodes; ++e) {
    run.learn(epsilon_of(learning, e));
    if ((e + 1) % learning.eval_every == 0 || e + 1 == learning.episodes) run.record(e + 1);
    if ((e + 1) % 10 == 0) progress(static_cast<double>(e + 1) / learning.episodes);
  }
  run.final_evaluation(learning.final_evals);
  TeamLearningOutput out = run.finish();
  progress(1.0);
  return out;
}

}  // namespace icosa::coordination::helm
