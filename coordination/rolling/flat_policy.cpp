#include "coordination/rolling/flat_policy.hpp"

#include <array>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "coordination/rolling/rolling_poi_domain.hpp"
#include "sim/config/atomic_file.hpp"
#include "sim/config/config_error.hpp"

namespace icosa::coordination {

FlatPolicy::FlatPolicy(QuadrantStateSpec state, std::size_t agents, SarsaParams params)
    : state_(state), coder_(quadrant_tile_coder()) {
  if (agents == 0) throw std::invalid_argument("flat policy: no agents");
  if (!(state_.poi_scale > 0.0) || !(state_.robot_scale > 0.0) || !(state_.min_distance > 0.0)) {
    throw std::invalid_argument("flat policy: the density scales and min_distance must be > 0");
  }
  learners_.reserve(agents);
  for (std::size_t i = 0; i < agents; ++i) {
    learners_.emplace_back(coder_.feature_count(), kRollingActions, params);
  }
}

void FlatPolicy::features(std::span<const sim::rolling::RollingRobot> robots,
                          std::span<const Poi> pois, std::size_t agent,
                          std::span<std::uint32_t> out) const {
  if (out.size() != coder_.active_count()) {
    throw std::invalid_argument("flat policy: feature buffer of the wrong size");
  }
  coder_.active_features_fixed(quadrant_state(state_, robots, pois, agent), out.data());
}

int FlatPolicy::choose_action(std::span<const sim::rolling::RollingRobot> robots,
                              std::span<const Poi> pois, std::size_t agent) const {
  std::array<std::uint32_t, 64> buffer;
  const std::span<std::uint32_t> f(buffer.data(), coder_.active_count());
  features(robots, pois, agent, f);
  return learner(agent).greedy(f);
}

nlohmann::json FlatPolicy::to_json() const {
  nlohmann::json learners = nlohmann::json::array();
  for (const auto& l : learners_) learners.push_back(l.to_json());
  return {{"kind", "flat_policy"},
          {"version", 1},
          {"state",
           {{"poi_scale", state_.poi_scale},
            {"robot_scale", state_.robot_scale},
            {"min_distance", state_.min_distance}}},
          {"coder", coder_.to_json()},
          {"learners", learners}};
}

FlatPolicy FlatPolicy::from_json(const nlohmann::json& json) {
  try {
    if (!json.is_object() || json.value("kind", "") != "flat_policy") {
      throw std::invalid_argument("not a flat policy (kind is not flat_policy)");
    }
    if (json.at("version").get<int>() != 1) {
      throw std::invalid_argument("unsupported flat policy version");
    }
    const auto& s = json.at("state");
    const QuadrantStateSpec state{s.at("poi_scale").get<double>(),
                                  s.at("robot_scale").get<double>(),
                                  s.at("min_distance").get<double>()};
    const auto& learners = json.at("learners");
    if (!learners.is_array() || learners.empty()) {
      throw std::invalid_argument("flat policy: no learners");
    }
    FlatPolicy policy(state, learners.size(), SarsaParams{});
    const TileCoder coder = TileCoder::from_json(json.at("coder"));
    if (coder.feature_count() != policy.coder_.feature_count()) {
      throw std::invalid_argument("flat policy: the tile coder does not match the state");
    }
    for (std::size_t i = 0; i < learners.size(); ++i) {
      LinearSarsa l = LinearSarsa::from_json(learners[i]);
      if (l.feature_count() != coder.feature_count() || l.actions() != kRollingActions) {
        throw std::invalid_argument("flat policy: learner " + std::to_string(i) +
                                    " does not fit the tile coder");
      }
      policy.learners_[i] = std::move(l);
    }
    return policy;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("flat policy: ") + e.what());
  }
}

void FlatPolicy::save(const std::filesystem::path& file) const {
  config::write_file_atomically(file, to_json().dump() + "\n");
}

FlatPolicy FlatPolicy::load(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw config::ConfigError(file.string() + ": cannot read the flat policy file");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return from_json(nlohmann::json::parse(text.str()));
  } catch (const nlohmann::json::exception& e) {
    throw config::ConfigError(file.string() + ": not valid JSON: " + e.what());
  } catch (const std::invalid_argument& e) {
    throw config::ConfigError(file.string() + ": " + e.what());
  }
}

}  // namespace icosa::coordination
