#pragma once

// HELM (section 6.2.1, Figure 6.8) for the rolling-robot POI domain: one low-level linear
// SARSA learner per robot, generic over the tasks (one POI = one task), on the tile-coded
// task state of task_state.hpp. The high level picks the task (POI) whose state has the
// highest max_a Q(s_p, a); the low level acts on that task's state.
//
// The policy file is JSON: {"kind": "helm_policy", "version": 1, "state": {...},
// "coder": {...}, "learners": [one linear_sarsa per robot]}. A team of a different size
// uses learner agent % learners for robot `agent`.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <span>
#include <vector>

#include "coordination/domains/poi_field.hpp"
#include "coordination/helm/task_state.hpp"
#include "coordination/learners/sarsa.hpp"
#include "coordination/learners/tile_coder.hpp"
#include "sim/abstract/abstract_world.hpp"

namespace icosa::coordination::helm {

class HelmPolicy {
 public:
  // `agents` learners with 3 actions (turn left, straight, turn right).
  HelmPolicy(TaskStateSpec state, std::size_t agents, learners::SarsaParams params);

  static HelmPolicy load(const std::filesystem::path& file);  // ConfigError on a bad file
  void save(const std::filesystem::path& file) const;         // written atomically
  nlohmann::json to_json() const;
  static HelmPolicy from_json(const nlohmann::json& json);  // std::invalid_argument

  std::size_t agent_count() const { return learners_.size(); }
  const TaskStateSpec& state_spec() const { return state_; }
  const learners::TileCoder& coder() const { return coder_; }
  learners::LinearSarsa& learner(std::size_t agent) { return learners_[agent % learners_.size()]; }
  const learners::LinearSarsa& learner(std::size_t agent) const {
    return learners_[agent % learners_.size()];
  }

  // The POI index robot `agent` picks: the highest max_a Q of its per-task states. Ties
  // between equal values break uniformly at random with tie_rng (untrained, every task ties:
  // without it all robots would pick POI 0); without tie_rng, the lowest index. Throws
  // std::invalid_argument when there are no POIs or no such robot.
  std::size_t choose_task(std::span<const sim::abstract::AbstractRobot> robots,
                          std::span<const domains::Poi> pois, std::size_t agent,
                          std::mt19937_64* tie_rng = nullptr) const;
  // max_a Q(s_p, a) of task `poi` for robot `agent`.
  double task_value(std::span<const sim::abstract::AbstractRobot> robots,
                    std::span<const domains::Poi> pois, std::size_t agent, std::size_t poi) const;
  // The greedy low-level action (AbstractAction) on the chosen task's state.
  int choose_action(std::span<const sim::abstract::AbstractRobot> robots,
                    std::span<const domains::Poi> pois, std::size_t agent) const;

  // The inner loop of learning. near_counts[p]: robots (all, the agent included) strictly
  // within density_radius of POI p. Writes the active features of the best task into
  // `best_features` and, when keep_poi < pois.size(), those of task keep_poi into
  // `keep_features` (the successor state of the task the agent was on). No allocation.
  struct TaskPick {
    std::size_t poi = 0;
    double value = 0.0;
  };
  TaskPick best_task(const sim::abstract::AbstractRobot& robot, std::size_t agent,
                     std::span<const domains::Poi> pois, std::span<const int> near_counts,
                     std::span<std::uint32_t> best_features, std::size_t keep_poi,
                     std::span<std::uint32_t> keep_features,
                     std::mt19937_64* tie_rng = nullptr) const;

 private:
  TaskStateSpec state_;
  learners::TileCoder coder_;
  std::vector<learners::LinearSarsa> learners_;
};

// near_counts[p] = robots strictly within `radius` of POI p.
void count_robots_near(std::span<const domains::Poi> pois,
                       std::span<const sim::abstract::AbstractRobot> robots, double radius,
                       std::span<int> near_counts);

}  // namespace icosa::coordination::helm
