# A quick open-loop rolling run (seconds): the shape of config/experiments/openloop_roll.yaml
# at a tiny budget, for trying `icosa learn roll` and for the CLI tests.
kind: openloop_roll
model: superball-openloop
complexity: 5
period_s: 4
episode_s: 5
teams_per_generation: 8
population_size: 4
replaced: 2
fitness: historical_average
episodes: 24
seed: 3
threads: 2
