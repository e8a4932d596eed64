# The HELM policy that config/missions/coordination.yaml's coordinator loads: HELM with
# task-specific difference rewards (helm-D) learned on the setting of Figure 6.11 (4 robots,
# 4 POIs in the corners of a 50 x 50 field; the same domain and constants as
# table6_2/corners_4x4.yaml, whose comments say where each number comes from, except the
# HELM density radius: this one run keeps beta = 10 m, with which it puts one robot at each
# corner; with 5 m, the Table 6.2 value, the same run leaves two corners unobserved, within
# the spread of single runs, which observe 3.2 of 4 on average), one run.
#   build/apps/cli/icosa learn coordinate config/experiments/coordination_policy.yaml \
#       --out runs/coordination
# writes runs/coordination/helm_policy_helm-D.json (a few seconds).
kind: abstract_poi
description: "HELM+D policy for the coordination mission (4 robots, 4 POIs at the corners)"
runs: 1
seed: 7
params:
  width: 50
  height: 50
  robots: 4
  pois: 4
  layout: corners
  beta: 10
  speed: 1.0
  turn_rad: 0.5
  steps: 300
  start_radius: 5
  density_radius: 10
  episodes: 600
  eval_every: 20
  final_evals: 5
  alpha: 0.1
  gamma: 0.95
  epsilon: 0.1
  epsilon_final: 0.01
  variants: [helm-D]
  figure: coordination_policy
  save_policy: helm_policy_{variant}.json
