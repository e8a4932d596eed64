# A quick version of table6_2/corners_4x4.yaml for tests and smoke runs (seconds): 3 runs of
# 100 episodes, HELM+D against flat+D. Constants as in table6_2/corners_4x4.yaml.
kind: abstract_poi
description: "quick: HELM+D vs flat+D, 4 robots, 4 POIs in the corners"
runs: 3
seed: 1
params:
  width: 50
  height: 50
  robots: 4
  pois: 4
  layout: corners
  beta: 10
  episodes: 100
  eval_every: 10
  final_evals: 3
  alpha: 0.1
  gamma: 0.95
  epsilon: 0.1
  epsilon_final: 0.01
  variants: [helm-D, flat-D]
  figure: quick_corners
