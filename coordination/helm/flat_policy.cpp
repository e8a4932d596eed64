#include "coordination/helm/flat_policy.hpp"

#include <array>
#include <stdexcept>
#include <string>

#include "coordination/helm/abstract_poi_domain.hpp"
#include "coordination/helm/policy_file.hpp"

namespace icosa::coordination::helm {

FlatPolicy::FlatPolicy(QuadrantStateSpec state, std::size_t agents, learners::SarsaParams params)
    : state_(state), coder_(quadrant_tile_coder()) {
  if (agents == 0) throw std::invalid_argument("flat policy: no agents");
  if (!(state_.poi_scale > 0.0) || !(state_.robot_scale > 0.0) || !(state_.min_distance > 0.0)) {
    throw std::invalid_argument("flat policy: the density scales and min_distance must be > 0");
  }
  learners_.reserve(agents);
  for (std::size_t i = 0; i < agents; ++i) {
    learners_.emplace_back(coder_.feature_count(), kAbstractActions, params);
  }
}

void FlatPolicy::features(std::span<const sim::abstract::AbstractRobot> robots,
                          std::span<const domains::Poi> pois, std::size_t agent,
                          std::span<std::uint32_t> out) const {
  if (out.size() != coder_.active_count()) {
    throw std::invalid_argument("flat policy: feature buffer of the wrong size");
  }
  coder_.active_features_fixed(quadrant_state(state_, robots, pois, agent), out.data());
}

int FlatPolicy::choose_action(std::span<const sim::abstract::AbstractRobot> robots,
                              std::span<const domains::Poi> pois, std::size_t agent) const {
  std::array<std::uint32_t, 64> buffer;
  const std::span<std::uint32_t> f(buffer.data(), coder_.active_count());
  features(robots, pois, agent, f);
  return learner(agent).greedy(f);
}

nlohmann::json FlatPolicy::to_json() const {
  return policy_to_json("flat_policy",
                        {{"poi_scale", state_.poi_scale},
                         {"robot_scale", state_.robot_scale},
                         {"min_distance", state_.min_distance}},
                        coder_, learners_);
}

FlatPolicy FlatPolicy::from_json(const nlohmann::json& json) {
  check_policy_header(json, "flat_policy", "flat policy");
  QuadrantStateSpec state;
  try {
    const auto& s = json.at("state");
    state = QuadrantStateSpec{s.at("poi_scale").get<double>(), s.at("robot_scale").get<double>(),
                              s.at("min_distance").get<double>()};
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("flat policy: ") + e.what());
  }
  FlatPolicy policy(state, 1, learners::SarsaParams{});
  policy.learners_ = policy_learners(json, policy.coder_, "flat policy");
  return policy;
}

void FlatPolicy::save(const std::filesystem::path& file) const {
  save_policy_file(file, to_json());
}

FlatPolicy FlatPolicy::load(const std::filesystem::path& file) {
  return load_policy_file<FlatPolicy>(file, "flat policy", &FlatPolicy::from_json);
}

}  // namespace icosa::coordination::helm
