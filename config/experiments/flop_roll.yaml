# Dissertation chapter 5 (5.3, Figure 5.4): flop and roll learned by cooperative coevolution
# with historical-average fitness. 24 populations (one per role), each individual a role's
# preferred rest length on the canonical equilateral and isosceles states; 50 random teams a
# generation, half of each population replaced; 60 s episodes scored by the distance gained
# toward a goal 100 m away in a direction drawn per episode. The robot is chapter 4's
# (superball-openloop: 2 kg rods, 0.2 m/s motors), so Figure 5.4 compares the two learners on
# one robot at one budget. `icosa learn roll config/experiments/flop_roll.yaml` (about 35
# minutes on 2 cores; Ctrl-C and --resume continue it).
kind: flop_roll
model: superball-openloop
episode_s: 60
goal_distance_m: 100
teams_per_generation: 50   # 5.3: "50 random teams are formed"
population_size: 10
replaced: 5                # 5.3: "each population eliminates half of its members"
mutation: {gene_rate: 0.2, step: 0.1}
fitness: historical_average
episodes: 5000
seed: 1
