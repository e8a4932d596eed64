# Dissertation chapter 4 (Figure 5.4 / 4.4): open-loop rolling of SUPERball learned by
# cooperative coevolution with historical-average fitness. n = 5 sub-intervals, t = 4 s,
# 60 s episodes, 10,000 episodes. `icosa learn roll config/experiments/openloop_roll.yaml`
# (about an hour on 2 cores; Ctrl-C and --resume continue it).
kind: openloop_roll
model: superball-openloop
complexity: 5
period_s: 4
episode_s: 60
teams_per_generation: 50   # 5.3: "50 random teams are formed"
population_size: 10
replaced: 5                # half of each population (5.3: "eliminates half of its members")
mutation: {gene_rate: 0.2, step: 0.1}
fitness: historical_average
episodes: 10000
seed: 1
