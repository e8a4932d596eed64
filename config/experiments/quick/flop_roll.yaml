# A small flop-and-roll learning run for the tests: 20 s episodes, 20 teams a generation,
# 8 generations (the full run is config/experiments/flop_roll.yaml).
kind: flop_roll
model: superball-openloop
episode_s: 20
teams_per_generation: 20
population_size: 10
replaced: 5
fitness: historical_average
episodes: 160
seed: 1
