# Figure 6.3: the bar problem with different levels of information (section 6.1.4.1).
# Run: icosa learn coordinate config/experiments/bar_ris.yaml
#
# Each week every agent picks a day; G = sum_d x_d e^(-x_d/c) (eq. 6.9). The dissertation
# leaves the sizes open; we use a congested bar in the style of Wolpert & Tumer's and
# Agogino & Tumer's bar-problem studies (many more agents than 7 * capacity, so the best
# week keeps six days at capacity and sends the rest to one sacrificed day:
# G* ~= 6 c / e = 8.83 for c = 4, while a uniform spread of 100 agents gives ~2.8).
# Learners: stateless action-value learners, Q(a) += alpha (r - Q(a)), epsilon-greedy with
# alpha = 0.1 and epsilon = 0.05 decaying, values that Agogino & Tumer use for such agents.
kind: bar_ris
description: Bar problem, D vs D+RIS vs G vs D with random partial information (Fig. 6.3)
runs: 20
seed: 1
params:
  agents: 100
  days: 7
  capacity: 4.0
  episodes: 3000          # weeks
  eval_every: 50          # greedy joint policy evaluated every 50 weeks
  final_window: 0.2       # converged G = mean of the last 20 % of the evaluations
  alpha: 0.1
  epsilon: 0.05
  epsilon_decay: 0.999
  variants: [D, D+RIS, G, L, D-random]
  # Random information: this fraction of the 7 days is visible, resampled at every decision
  # (rounded to whole days: 10 % and 20 % are both 1 day of 7).
  information_levels: [0.1, 0.3, 0.5, 0.7, 0.9]
