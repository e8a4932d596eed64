# flop_roll_superball.yaml with an energy budget (issue 25: a learner that trades speed for
# energy, a constrained score): an episode whose motors work at most 6 kJ (tension times
# reel-in speed, positive part, metered at the control instants) scores the distance it
# gains toward its goal; one that works more scores that distance times 6 kJ / its work. The
# fastest pool of flop_roll_superball.yaml works about 10.6 kJ in a 60 s episode (138 J/m over
# 77 m), so the budget asks for about 60 % of that. Other budgets give other points of the
# speed-energy front (scripts/reproduce-chapter5.sh superball_energy).
kind: flop_roll
model: superball
model_overrides: {motor: {min_rest_length_m: 0.65}}
control_period_s: 0.01
episode_s: 60
goal_distance_m: 100
teams_per_generation: 50
population_size: 10
replaced: 5
mutation: {gene_rate: 0.2, step: 0.1}
fitness: historical_average
energy_budget_kj: 6
episodes: 5000
seed: 1
