#pragma once

// Figure 6.6: the stochastic multi-robot problem (kind "stochastic_ris"). A stateful,
// two-layer version of the abstract problem: every `decision_interval` steps the top layer of
// each robot picks a desired location among targets_per_axis^2 candidates (a coarse grid of
// cell centres); the robot then rolls toward it at `speed` per step with noise (heading
// N(0, motion_noise) rad, step length speed * U(1 - motion_noise, 1 + motion_noise)), staying
// in the field. Robots start uniformly at random. The reward for a decision is the robot's
// reward at the next decision time (G, D from full information, D+RIS, D-random), computed
// on the robots' positions then. The top layer is linear SARSA(0) on the robot's own (x, y),
// tile coded (tiles x tilings per variable, joint). Performance: G averaged over an
// episode's decision times, of the greedy policy, over `eval_episodes` fixed start states.
// params: those of RisExperiment and read_poi_setup, plus agents, targets_per_axis, speed,
//   decision_interval, decisions, motion_noise, tiles, tilings, alpha, gamma, epsilon,
//   epsilon_decay, ris_samples (points per cell side for RIS discovery), eval_episodes.

#include <memory>

#include "coordination/experiments/experiment_kind.hpp"

namespace icosa::coordination::stateless {

std::unique_ptr<experiments::ExperimentKind> make_stochastic_experiment(
    const sim::config::YamlField& params);

}  // namespace icosa::coordination::stateless
