# flop_roll_superball.yaml learned on random hills (5.3.4: "After learning using maps with
# randomly-generated hills, we take the best policy"; "The robot climbs over small hills with
# grades of up to 33%", Figure 5.17). Every episode draws a fresh map (terrain_per_episode):
# hills up to 33 % (atan 0.33 = 18.26 degrees) of 3 m mean radius over a 150 m square, the
# robot set down on its first equilateral face against the ground at the origin. The text
# gives no hill size; 3 m (a hill about four robot diameters across) is "small". `icosa
# policy trials` measures the best pool on a map no episode drew (seed 2) and up a uniform
# 20 % incline.
kind: flop_roll
model: superball
model_overrides: {motor: {min_rest_length_m: 0.65}}
terrain: {type: hills, max_grade_deg: 18.26, seed: 1, extent_m: 150, hill_radius_m: 3}
terrain_per_episode: true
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
