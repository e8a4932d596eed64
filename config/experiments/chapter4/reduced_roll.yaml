# The chapter 4 learner at a reduced budget, the base of the comparisons that
# scripts/reproduce-chapter4.sh runs (Figure 3.1: fitness assignments over seeds 1-3;
# Figures 4.4 / 4.5: period and complexity sweeps). It changes only the keys named there
# (fitness, seed, period_s, complexity); everything else is the chapter 4 run's, but with
# 20 s episodes and 1,000 episodes (20 generations) instead of 60 s and 10,000.
kind: openloop_roll
model: superball-openloop
complexity: 5
period_s: 4
episode_s: 20
teams_per_generation: 50
population_size: 10
replaced: 5
mutation: {gene_rate: 0.2, step: 0.1}
fitness: historical_average
episodes: 1000
seed: 1
