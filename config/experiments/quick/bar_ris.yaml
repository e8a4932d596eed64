# A fast variant of ../bar_ris.yaml (a few seconds) for tests and smoke runs.
kind: bar_ris
description: Bar problem RIS, quick
runs: 2
seed: 1
params:
  agents: 100
  days: 7
  capacity: 4.0
  episodes: 600
  eval_every: 50
  final_window: 0.2
  alpha: 0.1
  epsilon: 0.05
  epsilon_decay: 0.995
  variants: [D, D+RIS, G, D-random]
  information_levels: [0.1, 0.5]
