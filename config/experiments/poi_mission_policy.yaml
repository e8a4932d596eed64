# The HELM policy of config/missions/poi_mission.yaml (shipped as
# config/policies/helm_poi_field.json): HELM with task-specific difference rewards on the
# rolling-robot POI domain laid out as the mission's field: 30 m x 30 m, the mission's 8
# POIs, 6 robots starting near the centre, observation distance 4 m.
# Calibrated to the shipped flop-and-roll policy (issue 12): speed_by_heading is the speed it
# gains toward a goal 100 m away in each of 12 directions, from its start on the first
# equilateral face (as the mission's robots start), metres per 60 s / 60, measured by
#   icosa policy trials config/policies/flop_roll.yaml --group directions_far
# (0, 30, ..., 330 degrees: 36.2, 27.8, 28.4, 38.9, 41.1, 30.6, 28.8, 41.7, 40.6, 27.8,
# 29.5, 32.7 m): three fast directions 120 degrees apart. It can turn by choosing another
# flop side, one flop (about 0.56 s) at a time, so a turn of 1 rad per 1 s step is within
# its reach.
#   build/apps/cli/icosa learn coordinate config/experiments/poi_mission_policy.yaml \
#       --out runs/poi_mission_policy
kind: abstract_poi
description: "HELM+D policy for the POI mission (6 robots, 8 POIs, 30 x 30 m)"
runs: 1
seed: 3
params:
  width: 30
  height: 30
  robots: 6
  poi_positions: [4, 4, 26, 4, 4, 26, 26, 26, 15, 3, 15, 27, 3, 15, 27, 15]
  beta: 4
  speed: 0.561                 # the mean of speed_by_heading
  speed_by_heading: [0.603, 0.464, 0.474, 0.648, 0.685, 0.511, 0.479, 0.694, 0.676, 0.464, 0.492, 0.545]
  turn_rad: 1.0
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
