# Flop and roll with 12 actuated muscles, the SUPERball prototype of 7.4 ("each SUPERball end
# cap houses a single ... motor ... Thus, we can currently control twelve tensile members").
# Which 12: the muscles of four of the eight equilateral faces that share no node (the two
# such sets are the icosahedron's two tetrahedral quartets of faces): every end cap lies on
# exactly one of these faces and drives one of its three muscles, so each end cap holds one
# motor, as on the prototype, and the set keeps the tetrahedral part of the symmetry. The
# other 12 muscles are passive springs held at their 0.9 m rest length (7.4: the passive
# cables keep their compression springs). Otherwise config/experiments/flop_roll.yaml at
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
actuated_muscles: [0, 3, 5, 6, 9, 10, 12, 15, 16, 19, 21, 22]  # faces (0,6,11) (1,5,9) (2,7,8) (3,4,10)
