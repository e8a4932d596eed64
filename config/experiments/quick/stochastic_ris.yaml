# A fast variant of ../stochastic_ris.yaml (a few seconds) for tests and smoke runs.
kind: stochastic_ris
description: Stochastic multi-robot RIS, quick
runs: 2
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
  alpha: 0.1
  gamma: 0.9
  epsilon: 0.1
  epsilon_decay: 0.995
  ris_samples: 5
  episodes: 300
  eval_every: 50
  eval_episodes: 2
  final_window: 0.2
  variants: [D, D+RIS, G, D-random]
  information_levels: [0.1, 0.5]
