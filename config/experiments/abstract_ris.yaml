# Figure 6.5: the abstract multi-robot problem with different levels of information
# (section 6.1.4.2). Run: icosa learn coordinate config/experiments/abstract_ris.yaml
#
# Every episode each agent picks a cell of the location grid and stands at its centre
# (one-shot, no state); G = sum_p v_p max(0, beta - min_a d(a, p)) (eq. 6.1).
# Sizes are our choice in the range of Agogino & Tumer's rover/POI domains (a team of about
# a dozen agents, as many POIs of different values, observation distance a fraction of the
# field): 12 agents, 12 POIs uniform in a 60 x 60 field, values in [1, 5], beta = 8.
# Locations (RIS) = actions = 3 x 3 cells (400). Stateless action-value learners with
# alpha = 0.1, epsilon = 0.1 decaying (Agogino & Tumer's settings for such agents).
kind: abstract_ris
description: Abstract multi-robot problem, D vs D+RIS vs G vs D with random information (Fig. 6.5)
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
  episodes: 3000
  eval_every: 50
  final_window: 0.2
  alpha: 0.1
  epsilon: 0.1
  epsilon_decay: 0.999
  variants: [D, D+RIS, G, L, D-random]
  # Random information: this fraction of the 400 cells is visible (exactly), resampled for
  # every agent at every decision.
  information_levels: [0.05, 0.1, 0.3, 0.5, 0.7, 0.9]
