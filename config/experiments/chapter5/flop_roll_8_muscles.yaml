# Flop and roll with 8 actuated muscles: the 12 of flop_roll_12_muscles.yaml less one muscle
# of each of its four node-disjoint equilateral faces (the side away from the face's lowest
# numbered node: m21, m19, m22, m16), so each of the four faces keeps two actuated sides.
# The other 16 muscles are passive at 0.9 m. Otherwise config/experiments/flop_roll.yaml at
# 1,500 episodes.
kind: flop_roll
model: superball-openloop
episode_s: 60
goal_distance_m: 100
teams_per_generation: 50
population_size: 10
replaced: 5
mutation: {gene_rate: 0.2, step: 0.1}
fitness: historical_average
episodes: 1500
seed: 1
actuated_muscles: [0, 3, 5, 6, 9, 10, 12, 15]
