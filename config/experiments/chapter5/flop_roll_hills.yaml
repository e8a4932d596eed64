# Flop and roll learned on random hills up to a 33 % grade (5.3.4: "After learning using maps
# with randomly-generated hills, we take the best policy"; Figure 5.17). One map (hills seed
# 1, 100 m square) for every episode: a batch of robots shares one world. `icosa policy
# trials` tests it on another map (seed 2) and on a 20 % incline. Otherwise
# config/experiments/flop_roll.yaml at 1,500 episodes.
kind: flop_roll
model: superball-openloop
terrain: {type: hills, max_grade_deg: 18.26, seed: 1, extent_m: 100, hill_radius_m: 3}  # atan(0.33)
episode_s: 60
goal_distance_m: 100
teams_per_generation: 50
population_size: 10
replaced: 5
mutation: {gene_rate: 0.2, step: 0.1}
fitness: historical_average
episodes: 1500
seed: 1
