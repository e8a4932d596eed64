# flop_roll_superball.yaml with the public code's length range and the hardware's motor limit:
# Iscen's NTRT flop-and-roll controller maps its genes to rest lengths of 0.6-1.1 m
# (shared/FACTS.md), and SUPERball's motors are built for 500 N (7.4). At 150 N, 84 % of the
# first generation's teams at 0.6-1.1 m are infeasible; at 500 N none.
kind: flop_roll
model: superball
model_overrides: {motor: {min_rest_length_m: 0.6, tension_limit_n: 500}}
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
