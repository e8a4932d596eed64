#include "coordination/rolling/rolling_learning.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "coordination/experiments/run_seed.hpp"
#include "coordination/rewards/poi_rewards.hpp"

namespace icosa::coordination {

RollingVariant rolling_variant_from_string(const std::string& name) {
  const auto dash = name.find('-');
  if (dash == std::string::npos) {
    throw std::invalid_argument("unknown variant '" + name +
                                "': use helm-D, helm-G, helm-L, flat-D, flat-G or flat-L");
  }
  const std::string method = name.substr(0, dash);
  RollingVariant v;
  if (method == "helm") {
    v.method = RollingMethod::helm;
  } else if (method == "flat") {
    v.method = RollingMethod::flat;
  } else {
    throw std::invalid_argument("unknown variant '" + name + "': the method is helm or flat");
  }
  try {
    v.reward = reward_kind_from_string(name.substr(dash + 1));
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument("unknown variant '" + name + "': the reward is G, L or D");
  }
  return v;
}

std::string to_string(RollingVariant variant) {
  return std::string(variant.method == RollingMethod::helm ? "helm-" : "flat-") +
         to_string(variant.reward);
}

TaskStateSpec task_state_spec(const RollingPoiSpec& spec) {
  return TaskStateSpec{spec.diagonal(), spec.density_radius, 4.0};
}

QuadrantStateSpec quadrant_state_spec(const RollingPoiSpec& spec) {
  const double half_diagonal = spec.diagonal() / 2.0;
  const double others = std::max<double>(1.0, static_cast<double>(spec.robots) - 1.0);
  // Every POI has value 1 in the layouts (poi_layout.hpp).
  return QuadrantStateSpec{std::max<double>(1.0, static_cast<double>(spec.pois)) / half_diagonal,
                           others / half_diagonal, 1.0};
}

RollingTeam::RollingTeam(const RollingPoiSpec& spec, RollingVariant variant, SarsaParams params)
    : variant_(variant) {
  if (variant.method == RollingMethod::helm) {
    helm_.emplace(task_state_spec(spec), spec.robots, params);
    active_ = helm_->coder().active_count();
  } else {
    flat_.emplace(quadrant_state_spec(spec), spec.robots, params);
    active_ = flat_->coder().active_count();
  }
  features_.assign(spec.robots * active_, 0);
  next_.assign(spec.robots * active_, 0);
  keep_.assign(spec.robots * active_, 0);
  near_.assign(spec.pois, 0);
  action_.assign(spec.robots, 0);
  task_.assign(spec.robots, 0);
  reward_.assign(spec.robots, 0.0);
}

void RollingTeam::set_epsilon(double epsilon) {
  if (helm_) {
    for (std::size_t i = 0; i < helm_->agent_count(); ++i) helm_->learner(i).set_epsilon(epsilon);
  } else {
    for (std::size_t i = 0; i < flat_->agent_count(); ++i) flat_->learner(i).set_epsilon(epsilon);
  }
}

EpisodeStats RollingTeam::episode(RollingPoiDomain& domain, std::mt19937_64& rng, bool learn) {
  // Both learners end the same way: the counts of the final positions.
  EpisodeStats stats = helm_ ? helm_episode(domain, rng, learn) : flat_episode(domain, rng, learn);
  stats.pois_observed = domain.pois_observed();
  stats.redundant_robots = domain.redundant_robots();
  return stats;
}

namespace {

double task_reward(RewardKind kind, const PoiField& field, std::span<const Vec2> agents,
                   std::size_t agent, std::size_t poi) {
  switch (kind) {
    case RewardKind::global:
      return field.poi_observation(poi, agents);
    case RewardKind::local:
      return poi_local_reward(field, agents, agent, poi);
    case RewardKind::difference:
      return poi_difference_reward(field, agents, agent, poi);
  }
  return 0.0;
}

}  // namespace

EpisodeStats RollingTeam::helm_episode(RollingPoiDomain& domain, std::mt19937_64& rng, bool learn) {
  HelmPolicy& policy = *helm_;
  domain.reset(rng);
  const std::size_t n = domain.robots().size();
  const auto pois = domain.pois();
  const double radius = policy.state_spec().density_radius;
  auto span_of = [&](std::vector<std::uint32_t>& v, std::size_t i) {
    return std::span<std::uint32_t>(v.data() + i * active_, active_);
  };
  EpisodeStats stats;
  if (pois.empty()) return stats;
  count_robots_near(pois, domain.robots(), radius, near_);
  for (std::size_t i = 0; i < n; ++i) {
    const auto pick = policy.best_task(domain.robots()[i], i, pois, near_, span_of(features_, i),
                                       pois.size(), {}, &rng);
    task_[i] = pick.poi;
    action_[i] = policy.learner(i).choose(span_of(features_, i), rng);
  }
  const int steps = domain.spec().steps;
  for (int t = 0; t < steps; ++t) {
    for (std::size_t i = 0; i < n; ++i) domain.act(i, action_[i]);
    domain.step();
    const auto positions = domain.positions();
    stats.score += domain.global_reward();
    if (learn) {
      for (std::size_t i = 0; i < n; ++i) {
        reward_[i] = task_reward(variant_.reward, domain.field(), positions, i, task_[i]);
      }
    }
    if (t + 1 == steps) {
      if (learn) {
        for (std::size_t i = 0; i < n; ++i) {
          policy.learner(i).update_terminal(span_of(features_, i), action_[i], reward_[i]);
        }
      }
      break;
    }
    const auto robots = domain.robots();
    count_robots_near(pois, robots, radius, near_);
    for (std::size_t i = 0; i < n; ++i) {
      const auto pick = policy.best_task(robots[i], i, pois, near_, span_of(next_, i), task_[i],
                                         span_of(keep_, i), &rng);
      LinearSarsa& q = policy.learner(i);
      const int next_action = q.choose(span_of(next_, i), rng);
      if (learn) {
        // SARSA on the task just acted on: its successor state and the action the policy
        // takes there (the new task's action when the robot stays on it).
        const int kept_action =
            pick.poi == task_[i] ? next_action : q.choose(span_of(keep_, i), rng);
        q.update(span_of(features_, i), action_[i], reward_[i], span_of(keep_, i), kept_action);
      }
      task_[i] = pick.poi;
      action_[i] = next_action;
    }
    std::swap(features_, next_);
  }
  return stats;
}

EpisodeStats RollingTeam::flat_episode(RollingPoiDomain& domain, std::mt19937_64& rng, bool learn) {
  FlatPolicy& policy = *flat_;
  domain.reset(rng);
  const std::size_t n = domain.robots().size();
  const auto pois = domain.pois();
  auto span_of = [&](std::vector<std::uint32_t>& v, std::size_t i) {
    return std::span<std::uint32_t>(v.data() + i * active_, active_);
  };
  for (std::size_t i = 0; i < n; ++i) {
    policy.features(domain.robots(), pois, i, span_of(features_, i));
    action_[i] = policy.learner(i).choose(span_of(features_, i), rng);
  }
  EpisodeStats stats;
  const int steps = domain.spec().steps;
  for (int t = 0; t < steps; ++t) {
    for (std::size_t i = 0; i < n; ++i) domain.act(i, action_[i]);
    domain.step();
    const auto positions = domain.positions();
    const double g = domain.global_reward();
    stats.score += g;
    if (learn) {
      for (std::size_t i = 0; i < n; ++i) {
        switch (variant_.reward) {
          case RewardKind::global:
            reward_[i] = g;
            break;
          case RewardKind::local:
            reward_[i] = local_reward(domain.field(), positions, i);
            break;
          case RewardKind::difference:
            reward_[i] = difference_reward(domain.field(), positions, i);
            break;
        }
      }
    }
    if (t + 1 == steps) {
      if (learn) {
        for (std::size_t i = 0; i < n; ++i) {
          policy.learner(i).update_terminal(span_of(features_, i), action_[i], reward_[i]);
        }
      }
      break;
    }
    const auto robots = domain.robots();
    for (std::size_t i = 0; i < n; ++i) {
      policy.features(robots, pois, i, span_of(next_, i));
      LinearSarsa& q = policy.learner(i);
      const int next_action = q.choose(span_of(next_, i), rng);
      if (learn) {
        q.update(span_of(features_, i), action_[i], reward_[i], span_of(next_, i), next_action);
      }
      action_[i] = next_action;
    }
    std::swap(features_, next_);
  }
  return stats;
}

RollingRunOutput run_rolling(const RollingPoiSpec& spec, const RollingLearningParams& learning,
                             RollingVariant variant, std::uint64_t seed,
                             const std::function<void(double)>& progress,
                             std::optional<std::uint64_t> layout_seed) {
  if (learning.episodes < 1 || learning.eval_every < 1 || learning.final_evals < 1) {
    throw std::invalid_argument("rolling learning: episodes, eval_every, final_evals must be >= 1");
  }
  RollingPoiDomain domain(
      spec, make_rolling_pois(spec, layout_seed ? *layout_seed : splitmix64(seed ^ 0x706f6973ull)));
  SarsaParams sarsa = learning.sarsa;
  if (variant.method == RollingMethod::helm && learning.helm_alpha)
    sarsa.alpha = *learning.helm_alpha;
  if (variant.method == RollingMethod::flat && learning.flat_alpha)
    sarsa.alpha = *learning.flat_alpha;
  RollingTeam team(spec, variant, sarsa);
  std::mt19937_64 learn_rng(splitmix64(seed));
  const std::uint64_t eval_seed = splitmix64(seed ^ 0x6576616cull);
  RollingRunOutput out;
  const std::uint64_t steps_per_episode =
      static_cast<std::uint64_t>(spec.steps) * static_cast<std::uint64_t>(spec.robots);

  auto evaluate = [&](std::uint64_t eval_seed_value) {
    team.set_epsilon(0.0);
    std::mt19937_64 rng(eval_seed_value);
    const EpisodeStats stats = team.episode(domain, rng, false);
    out.agent_steps += steps_per_episode;
    return stats;
  };
  auto record = [&](int episodes_done) {
    const EpisodeStats stats = evaluate(eval_seed);
    out.episodes.push_back(episodes_done);
    out.score.push_back(stats.score);
    out.pois_observed.push_back(static_cast<double>(stats.pois_observed));
  };

  record(0);
  const double eps0 = learning.sarsa.epsilon;
  const double eps1 = std::min(learning.epsilon_final, eps0);
  for (int e = 0; e < learning.episodes; ++e) {
    const double fraction =
        learning.episodes > 1 ? static_cast<double>(e) / (learning.episodes - 1) : 1.0;
    team.set_epsilon(eps0 > 0.0 && eps1 > 0.0 ? eps0 * std::pow(eps1 / eps0, fraction)
                                              : eps0 * (1.0 - fraction));
    team.episode(domain, learn_rng, true);
    out.agent_steps += steps_per_episode;
    if ((e + 1) % learning.eval_every == 0 || e + 1 == learning.episodes) record(e + 1);
    if ((e + 1) % 10 == 0) progress(static_cast<double>(e + 1) / learning.episodes);
  }
  for (int k = 0; k < learning.final_evals; ++k) {
    const EpisodeStats stats = evaluate(splitmix64(eval_seed + 1 + static_cast<std::uint64_t>(k)));
    out.final_score += stats.score / learning.final_evals;
    out.final_pois_observed += static_cast<double>(stats.pois_observed) / learning.final_evals;
    out.final_redundant_robots +=
        static_cast<double>(stats.redundant_robots) / learning.final_evals;
  }
  out.convergence_episode = out.episodes.back();
  for (std::size_t k = 0; k < out.score.size(); ++k) {
    const std::size_t from = k >= 2 ? k - 2 : 0;
    double mean = 0.0;
    for (std::size_t j = from; j <= k; ++j) mean += out.score[j];
    mean /= static_cast<double>(k - from + 1);
    if (mean >= 0.9 * out.final_score) {
      out.convergence_episode = out.episodes[k];
      break;
    }
  }
  out.helm = std::move(team.helm());
  out.flat = std::move(team.flat());
  progress(1.0);
  return out;
}

}  // namespace icosa::coordination
