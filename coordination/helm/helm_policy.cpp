#include "coordination/helm/helm_policy.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "coordination/helm/abstract_poi_domain.hpp"
#include "coordination/helm/policy_file.hpp"

namespace icosa::coordination::helm {
namespace {

// Picks the best of a stream of values, equal ones uniformly at random (reservoir sampling:
// the k-th equal value replaces the pick with probability 1/k). Without a generator the
// first of equal values stays.
class TieBreak {
 public:
  explicit TieBreak(std::mt19937_64* rng) : rng_(rng) {}
  // Whether `value` becomes the pick over the current best.
  bool take(double value, double best) {
    if (value > best) {
      equal_ = 1;
      return true;
    }
    if (value < best || rng_ == nullptr) return false;
    ++equal_;
    return std::uniform_int_distribution<std::size_t>(0, equal_ - 1)(*rng_) == 0;
  }

 private:
  std::mt19937_64* rng_;
  std::size_t equal_ = 0;
};

}  // namespace

HelmPolicy::HelmPolicy(TaskStateSpec state, std::size_t agents, learners::SarsaParams params)
    : state_(state), coder_(task_tile_coder(state)) {
  if (agents == 0) throw std::invalid_argument("HELM policy: no agents");
  if (!(state_.distance_max > 0.0) || !(state_.density_radius > 0.0) ||
      !(state_.density_max > 0.0)) {
    throw std::invalid_argument(
        "HELM policy: distance_max, density_radius, density_max must be > 0");
  }
  learners_.reserve(agents);
  for (std::size_t i = 0; i < agents; ++i) {
    learners_.emplace_back(coder_.feature_count(), kAbstractActions, params);
  }
}

void count_robots_near(std::span<const domains::Poi> pois,
                       std::span<const sim::abstract::AbstractRobot> robots, double radius,
                       std::span<int> near_counts) {
  const double r2 = radius * radius;
  for (std::size_t p = 0; p < pois.size(); ++p) {
    const domains::Vec2 at = pois[p].position;
    int count = 0;
    for (const auto& r : robots) {
      const double dx = r.x_m - at.x;
      const double dy = r.y_m - at.y;
      count += dx * dx + dy * dy < r2 ? 1 : 0;
    }
    near_counts[p] = count;
  }
}

HelmPolicy::TaskPick HelmPolicy::best_task(const sim::abstract::AbstractRobot& robot,
                                           std::size_t agent, std::span<const domains::Poi> pois,
                                           std::span<const int> near_counts,
                                           std::span<std::uint32_t> best_features,
                                           std::size_t keep_poi,
                                           std::span<std::uint32_t> keep_features,
                                           std::mt19937_64* tie_rng) const {
  const learners::LinearSarsa& q = learner(agent);
  const std::size_t active = coder_.active_count();
  std::array<std::uint32_t, 64> features;
  std::array<double, learners::LinearSarsa::kMaxActions> values;
  const std::span<std::uint32_t> f(features.data(), active);
  const double r2 = state_.density_radius * state_.density_radius;
  TaskPick best{0, -std::numeric_limits<double>::infinity()};
  TieBreak ties(tie_rng);
  const RobotFrame frame = robot_frame(robot);
  for (std::size_t p = 0; p < pois.size(); ++p) {
    const double dx = pois[p].position.x - robot.x_m;
    const double dy = pois[p].position.y - robot.y_m;
    const int self = dx * dx + dy * dy < r2 ? 1 : 0;
    const TaskState s = task_state(state_, frame, pois[p].position, near_counts[p] - self);
    coder_.active_features_fixed(s, f.data());
    q.q_all(f, values);
    double v = values[0];
    for (int a = 1; a < kAbstractActions; ++a) v = std::max(v, values[static_cast<std::size_t>(a)]);
    if (ties.take(v, best.value)) {
      best = {p, v};
      std::copy(f.begin(), f.end(), best_features.begin());
    }
    if (p == keep_poi) std::copy(f.begin(), f.end(), keep_features.begin());
  }
  return best;
}

std::size_t HelmPolicy::choose_task(std::span<const sim::abstract::AbstractRobot> robots,
                                    std::span<const domains::Poi> pois, std::size_t agent,
                                    std::mt19937_64* tie_rng) const {
  if (pois.empty()) throw std::invalid_argument("HELM policy: no POIs to choose from");
  if (agent >= robots.size()) throw std::invalid_argument("HELM policy: no such robot");
  std::size_t best = 0;
  double best_value = -std::numeric_limits<double>::infinity();
  TieBreak ties(tie_rng);
  for (std::size_t p = 0; p < pois.size(); ++p) {
    const double v = task_value(robots, pois, agent, p);
    if (ties.take(v, best_value)) {
      best = p;
      best_value = v;
    }
  }
  return best;
}

double HelmPolicy::task_value(std::span<const sim::abstract::AbstractRobot> robots,
                              std::span<const domains::Poi> pois, std::size_t agent,
                              std::size_t poi) const {
  std::array<std::uint32_t, 64> features;
  const std::span<std::uint32_t> f(features.data(), coder_.active_count());
  coder_.active_features(task_state(state_, robots, pois, agent, poi), f);
  return learner(agent).max_q(f);
}

int HelmPolicy::choose_action(std::span<const sim::abstract::AbstractRobot> robots,
                              std::span<const domains::Poi> pois, std::size_t agent) const {
  const std::size_t poi = choose_task(robots, pois, agent);
  std::array<std::uint32_t, 64> features;
  const std::span<std::uint32_t> f(features.data(), coder_.active_count());
  coder_.active_features(task_state(state_, robots, pois, agent, poi), f);
  return learner(agent).greedy(f);
}

nlohmann::json HelmPolicy::to_json() const {
  return policy_to_json("helm_policy",
                        {{"distance_max", state_.distance_max},
                         {"density_radius", state_.density_radius},
                         {"density_max", state_.density_max}},
                        coder_, learners_);
}

HelmPolicy HelmPolicy::from_json(const nlohmann::json& json) {
  check_policy_header(json, "helm_policy", "HELM policy");
  TaskStateSpec state;
  try {
    const auto& s = json.at("state");
    state = TaskStateSpec{s.at("distance_max").get<double>(), s.at("density_radius").get<double>(),
                          s.at("density_max").get<double>()};
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("HELM policy: ") + e.what());
  }
  HelmPolicy policy(state, 1, learners::SarsaParams{});
  policy.learners_ = policy_learners(json, policy.coder_, "HELM policy");
  return policy;
}

void HelmPolicy::save(const std::filesystem::path& file) const {
  save_policy_file(file, to_json());
}

HelmPolicy HelmPolicy::load(const std::filesystem::path& file) {
  return load_policy_file<HelmPolicy>(file, "HELM policy", &HelmPolicy::from_json);
}

}  // namespace icosa::coordination::helm
