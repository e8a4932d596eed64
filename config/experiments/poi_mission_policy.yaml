# The HELM policy of config/missions/poi_mission.yaml (shipped as
# config/policies/helm_poi_field.json): HELM with task-specific difference rewards on the
# rolling-robot POI domain laid out as the mission's field: 30 m x 30 m, the mission's 8
# POIs, 6 robots starting near the centre, observation distance 4 m. The robots roll
# 0.55 m per 1 s step (the shipped flop-and-roll policy's mean speed, 33 m/min).
#   build/apps/icosa/icosa learn coordinate config/experiments/poi_mission_policy.yaml \
#       --out runs/poi_mission_policy
kind: rolling_poi
description: "HELM+D policy for the POI mission (6 robots, 8 POIs, 30 x 30 m)"
runs: 1
seed: 3
params:
  width: 30
  height: 30
  robots: 6
  poi_positions: [4, 4, 26, 4, 4, 26, 26, 26, 15, 3, 15, 27, 3, 15, 27, 15]
  beta: 4
  speed: 0.55
  turn_rad: 0.5
  steps: 150
  start_radius: 4.5
  density_radius: 4
  episodes: 1000
  eval_every: 20
  final_evals: 5
  alpha: 0.1
  gamma: 0.95
  epsilon: 0.1
  epsilon_final: 0.01
  variants: [helm-D]
  figure: poi_mission_policy
  save_policy: helm_policy_{variant}.json
