# A fast variant of ../abstract_ris.yaml (a few seconds) for tests and smoke runs.
kind: abstract_ris
description: Abstract multi-robot RIS, quick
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
  episodes: 600
  eval_every: 50
  final_window: 0.2
  alpha: 0.1
  epsilon: 0.1
  epsilon_decay: 0.995
  variants: [D, D+RIS, G, D-random]
  information_levels: [0.1, 0.5]
