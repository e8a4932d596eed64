#pragma once

// The flat baseline of section 6.2.3: one linear SARSA learner per robot on the 8-variable
// quadrant state (quadrant_state.hpp), per-variable tile coding, 3 actions.
// Policy file: {"kind": "flat_policy", "version": 1, "state": {...}, "coder": {...},
// "learners": [...]}; robot `agent` uses learner agent % learners.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <span>
#include <vector>

#include "coordination/domains/poi_field.hpp"
#include "coordination/helm/quadrant_state.hpp"
#include "coordination/learners/sarsa.hpp"
#include "coordination/learners/tile_coder.hpp"
#include "sim/abstract/abstract_world.hpp"

namespace icosa::coordination::helm {

class FlatPolicy {
 public:
  FlatPolicy(QuadrantStateSpec state, std::size_t agents, learners::SarsaParams params);

  static FlatPolicy load(const std::filesystem::path& file);  // ConfigError on a bad file
  void save(const std::filesystem::path& file) const;
  nlohmann::json to_json() const;
  static FlatPolicy from_json(const nlohmann::json& json);  // std::invalid_argument

  std::size_t agent_count() const { return learners_.size(); }
  const QuadrantStateSpec& state_spec() const { return state_; }
  const learners::TileCoder& coder() const { return coder_; }
  learners::LinearSarsa& learner(std::size_t agent) { return learners_[agent % learners_.size()]; }
  const learners::LinearSarsa& learner(std::size_t agent) const {
    return learners_[agent % learners_.size()];
  }

  // Active features of robot `agent`'s quadrant state (coder().active_count() entries).
  void features(std::span<const sim::abstract::AbstractRobot> robots,
                std::span<const domains::Poi> pois, std::size_t agent,
                std::span<std::uint32_t> out) const;
  // The greedy action (AbstractAction).
  int choose_action(std::span<const sim::abstract::AbstractRobot> robots,
                    std::span<const domains::Poi> pois, std::size_t agent) const;

 private:
  QuadrantStateSpec state_;
  learners::TileCoder coder_;
  std::vector<learners::LinearSarsa> learners_;
};

}  // namespace icosa::coordination::helm
