# Flop and roll on 5.3's robot, the superball preset: "each strut is 1.5m in length, 3 kg in
# weight ... 24 active muscles ... a rate of change in length of 0.3 m/s, and the elasticity
# coefficient for the muscles is 3 kN/m" (5.3). Otherwise the chapter 5 run
# (config/experiments/flop_roll.yaml): 24 role populations of 10, 50 teams a generation, half
# replaced, historical average, 60 s episodes toward a goal 100 m away.
#   Rest lengths 0.65-1.1 m, from the text: 1.1 m is the cable's "maximum length of 1.1
#   meters" (4.1), and 0.65 m the shortest muscle length of the dissertation's gait ("The
#   shortest length for the muscles is 0.65 m and the longest is 1.05 m", 5.3.3). The preset's
#   0.5 m floor (Figure 4.1) leaves 96 % of random teams infeasible (shared/FACTS.md).
#   Tension limit 150 N (7.1: "The motors cannot handle tensions that are higher than a given
#   threshold (150 N)"), the preset's. flop_roll_superball_500n.yaml is the public code's
#   0.6-1.1 m with the hardware's 500 N beside it.
#   Control at 100 Hz: SUPERball's controllers run at 100 Hz (Table 7.1).
# `icosa learn roll config/experiments/chapter5/flop_roll_superball.yaml` (about 40 minutes on
# one core; Ctrl-C and --resume continue it). scripts/reproduce-chapter5.sh superball runs
# seeds 1-3 of both.
kind: flop_roll
model: superball
model_overrides: {motor: {min_rest_length_m: 0.65}}
control_period_s: 0.01
episode_s: 60
goal_distance_m: 100
teams_per_generation: 50
population_size: 10
replaced: 5
mutation: {gene_rate: 0.2, step: 0.1}
fitness: historical_average
episodes: 5000
seed: 1
