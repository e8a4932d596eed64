# Figure 6.6: the stochastic multi-robot problem with different levels of information
# (section 6.1.4.3). Run: icosa learn coordinate config/experiments/stochastic_ris.yaml
#
# The field and POIs are those of abstract_ris.yaml (12 robots, 12 POIs uniform in 60 x 60,
# values in [1, 5], beta = 8). Two layers: every 5 steps each robot's top layer picks a
# desired location among 6 x 6 candidates (coarse grid centres); the robot rolls there at
# 2 units/step with heading noise N(0, 0.2 rad) and step-length noise +-20 %; an episode has
# 6 decisions (30 steps), starting from uniform random positions. The reward for a decision
# is taken at the next decision time. Top layer: linear SARSA(0) on the robot's (x, y), tile
# coded with 11 tiles x 4 tilings (section 6.2.2), alpha = 0.1, gamma = 0.9, epsilon = 0.1
# decaying. RIS locations: 3 x 3 cells (400); each cell's RIS is discovered (lazily) with
# robots tried at 3 x 3 points per cell, so it covers robots anywhere in their cells.
kind: stochastic_ris
description: Stochastic multi-robot problem, D vs D+RIS vs G vs D with random information (Fig. 6.6)
runs: 20
seed: 1
params:
  width: 60.0
  height: 60.0
  cell_size: 3.0
  beta: 8.0
  pois: 12
  layout: uniform
  layout_seed: 3
  poi_value_min: 1.0
  poi_value_max: 5.0
  agents: 12
  targets_per_axis: 6
  speed: 2.0
  decision_interval: 5
  decisions: 6
  motion_noise: 0.2
  tiles: 11
  tilings: 4
  alpha: 0.1
  gamma: 0.9
  epsilon: 0.1
  epsilon_decay: 0.999
  ris_samples: 5
  episodes: 2000
  eval_every: 50
  eval_episodes: 4       # greedy policy scored on 4 fixed start states per evaluation
  final_window: 0.2
  variants: [D, D+RIS, G, L, D-random]
  information_levels: [0.05, 0.1, 0.3, 0.5, 0.7, 0.9]
