# Figure 6.12: 4 robots, 4 POIs concentrated in one corner of a larger (100 x 100) field.
# Domain (section 6.2.2): robots roll at a fixed speed of 1 m per step and choose every step
# between turning left, going straight and turning right by 0.5 rad (the AbstractWorld default;
# a 2 m turning circle, so a robot can circle a POI well inside beta); episodes of 300 steps;
# robots start within 5 m of the centre with random headings.
# beta = 10 m: the dissertation leaves it open; its RIS of D in the same domain (6.1.4.2) lies
# within radius 20 = 2 beta.
# HELM density radius ("robot density around the POI"): the other robots within 5 m = beta / 2
# of the POI, the robots at it (a robot there circles it at about 2 m; one at beta / 2 gets at
# least half the observation) rather than those passing within beta. Measured on 12/12 and
# 24/24 (docs/results.md): 5 m beats beta by 8-12 % in score; 3-6 m score alike, 7 and 10 m lower.
# Learning (Agogino & Tumer rover-domain RL; Sutton & Barto tile coding): linear SARSA(0),
# 11 tiles x 4 tilings per variable, gamma 0.95 (a horizon of ~20 steps, the distance from the
# centre to the POIs), epsilon 0.1 decaying geometrically to 0.01 at the last episode,
# initial Q 0. alpha is the step per state: HELM has 4 active features (joint tiling),
# the flat learner 32 (per-variable tilings).
# Curves: one greedy evaluation episode every eval_every learning episodes; final metrics:
# the mean of final_evals greedy episodes after learning.
# alpha 0.1 for both learners (as the other 4-robot file).
kind: abstract_poi
description: "HELM vs flat learning, rewards D/G/L: 4 robots, 4 POIs in one corner, 100 x 100 (Fig. 6.12)"
runs: 20
seed: 612
params:
  width: 100
  height: 100
  robots: 4
  pois: 4
  layout: one_corner
  beta: 10
  speed: 1.0
  turn_rad: 0.5
  steps: 300
  start_radius: 5
  density_radius: 5
  episodes: 600
  eval_every: 20
  final_evals: 5
  alpha: 0.1
  gamma: 0.95
  epsilon: 0.1
  epsilon_final: 0.01
  initial_q: 0
  variants: [helm-D, helm-G, helm-L, flat-D, flat-G, flat-L]
  figure: fig6_12
