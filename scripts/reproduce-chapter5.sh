#!/usr/bin/env bash
# Reproduces the flop-and-roll results of dissertation chapter 5 (docs/results.md) into
# runs/chapter5/:
#   flop_roll/            the chapter 5 run (config/experiments/flop_roll.yaml): seed 1, 5,000
#                         episodes of 60 s
#   seeds/flop_sS/, seeds/openloop_sS/   Figure 5.4 paired: flop and roll and the open-loop
#                         learner (chapter 4's file) on the same robot, seeds 2-3, 1,500
#                         episodes (seed 1: the main runs here and in runs/chapter4/)
#   muscles12/, muscles8/, hills/        config/experiments/chapter5/*.yaml
#   superball/            flop and roll on 5.3's robot (the superball preset), 1,500 episodes
#   superball_text/sS/, superball_500n/sS/   5.3's robot learned as 5.3 describes it
#                         (config/experiments/chapter5/flop_roll_superball*.yaml), seeds 1-3,
#                         5,000 episodes each
#   superball_hills/sS/   the same on fresh random hills every episode
#                         (flop_roll_superball_hills.yaml), seeds 1-3
#   superball_energy/bB/  5.3's robot with an energy budget, 6, 8, 4 kJ per 60 s episode
#   superball_curves.csv/.gp/.png   their learning curves (superball_summary)
#   trials/NAME/          icosa policy trials of each best policy (5.3.1-5.3.5)
#   fig5_4.csv/.gp/.png   the learning curves side by side
# Every run checkpoints each generation: running the script again resumes where it stopped.
# Usage: scripts/reproduce-chapter5.sh [main|seeds|variants|superball|superball_hills|superball_energy|superball_summary|trials|summary]...
#        (default: all of them, in that order)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# ICOSA: the executable to use (a copy keeps long runs going while the build tree relinks; with
# LD_LIBRARY_PATH on a copy of build/lib, its libraries too)
icosa="${ICOSA:-${ICOSA_BUILD_DIR:-$root/build}/apps/cli/icosa}"
out="$root/runs/chapter5"
cd "$root"
. "$root/scripts/experiment-variant.sh"
mkdir -p "$out/variants"

# variant BASE NAME KEY=VALUE...: BASE with those keys replaced, as runs/chapter5/variants/NAME.yaml
variant() { local base="$1"; shift; experiment_variant "$base" "$out/variants" "$@"; }

learn() {  # learn FILE DIR (THREADS: threads per run, default the file's)
  "$icosa" learn roll "$1" --out "$2" --resume ${THREADS:+--threads "$THREADS"}
}

main_run() { learn config/experiments/flop_roll.yaml "$out/flop_roll"; }

# Seed 1 of both learners is the first 1,500 episodes of the main runs (a run's curve does not
# depend on its budget), so only seeds 2 and 3 run here.
seed_runs() {
  for seed in 2 3; do
    learn "$(variant config/experiments/flop_roll.yaml "flop_s$seed" seed=$seed episodes=1500)" \
      "$out/seeds/flop_s$seed"
    learn "$(variant config/experiments/openloop_roll.yaml "openloop_s$seed" seed=$seed \
      episodes=1500)" "$out/seeds/openloop_s$seed"
  done
}

variant_runs() {
  for name in muscles12:flop_roll_12_muscles muscles8:flop_roll_8_muscles hills:flop_roll_hills; do
    learn "config/experiments/chapter5/${name#*:}.yaml" "$out/${name%%:*}"
  done
  # 5.3's robot (config/robots/superball.yaml: 3 kg struts, 0.3 m/s motors, 0.5-1.1 m).
  learn "$(variant config/experiments/flop_roll.yaml superball episodes=1500 model=superball)" \
    "$out/superball"
}

# 5.3's robot at 100 Hz: the text's lengths and limit (0.65-1.1 m, 150 N) and the public code's
# with the hardware's limit (0.6-1.1 m, 500 N), seeds 1-3 of each.
superball_runs() {
  for name in text:flop_roll_superball 500n:flop_roll_superball_500n; do
    for seed in 1 2 3; do
      learn "$(variant "config/experiments/chapter5/${name#*:}.yaml" "superball_${name%%:*}_s$seed" \
        seed=$seed)" "$out/superball_${name%%:*}/s$seed"
    done
  done
}

# The speed-energy front: 5.3's robot learned with an energy budget per episode at several
# budgets (flop_roll_superball_energy.yaml; no budget is superball_text/s1).
superball_energy_runs() {
  for budget in 6 8 4; do
    learn "$(variant config/experiments/chapter5/flop_roll_superball_energy.yaml \
      "superball_energy_b$budget" energy_budget_kj=$budget)" "$out/superball_energy/b$budget"
  done
}

superball_hills_runs() {
  for seed in 1 2 3; do
    learn "$(variant config/experiments/chapter5/flop_roll_superball_hills.yaml \
      "superball_hills_s$seed" seed=$seed)" "$out/superball_hills/s$seed"
  done
}

trial_runs() {
  "$icosa" policy trials config/policies/flop_roll.yaml --out "$out/trials/shipped"
  for name in flop_roll muscles12 muscles8 hills superball; do
    [ -f "$out/$name/best_policy.yaml" ] &&
      "$icosa" policy trials "$out/$name/best_policy.yaml" --out "$out/trials/$name"
  done
  return 0
}

# Figure 5.4: best team per generation against episodes, both learners, every seed.
summary() {
  {
    echo "learner,seed,generation,episodes,best_m,mean_m"
    for seed in 1 2 3; do
      for learner in flop openloop; do
        f="$out/seeds/${learner}_s$seed/curve.csv"
        if [ "$seed" = 1 ]; then
          f="$out/flop_roll/curve.csv"
          [ "$learner" = openloop ] && f="$root/runs/chapter4/openloop_roll/curve.csv"
        fi
        [ -f "$f" ] && tail -n +2 "$f" | awk -F, -v l=$learner -v s=$seed \
          '$2 <= 1500 {print l "," s "," $1 "," $2 "," $3 "," $4}'
      done
    done
  } > "$out/fig5_4.csv"
  cat > "$out/fig5_4.gp" <<'GP'
set terminal pngcairo size 1000,650
set output 'fig5_4.png'
set datafile separator ','
set title 'Figure 5.4: best team of each generation, flop and roll (toward the goal) against open loop (any way)'
set xlabel 'episodes'
set ylabel 'metres in one 60 s episode'
set key bottom right
plot for [s=1:3] 'fig5_4.csv' using (strcol(1) eq "flop" && $2 == s ? $4 : 1/0):5 skip 1 with lines lw 2 title sprintf('flop and roll, seed %d', s), \
     for [s=1:3] 'fig5_4.csv' using (strcol(1) eq "openloop" && $2 == s ? $4 : 1/0):5 skip 1 with lines dt 2 title sprintf('open loop, seed %d', s)
GP
  if command -v gnuplot > /dev/null; then (cd "$out" && gnuplot fig5_4.gp); fi
  echo "wrote $out/fig5_4.csv (and .png)"
}

# 5.3's robot: the best team of each generation, every seed of both length ranges.
superball_summary() {
  {
    echo "variant,seed,generation,episodes,best_m,mean_m,infeasible_fraction"
    for variant in text 500n hills; do
      for seed in 1 2 3; do
        dir="$out/superball_$variant/s$seed"
        [ "$variant" = hills ] && dir="$out/superball_hills/s$seed"
        [ -f "$dir/curve.csv" ] && tail -n +2 "$dir/curve.csv" |
          awk -F, -v v=$variant -v s=$seed '{print v "," s "," $1 "," $2 "," $3 "," $4 "," $5}'
      done
    done
  } > "$out/superball_curves.csv"
  cat > "$out/superball_curves.gp" <<'GP'
set terminal pngcairo size 1000,650
set output 'superball_curves.png'
set datafile separator ','
set title "5.3's robot at 100 Hz: best team of each generation (m gained toward the goal in 60 s)"
set xlabel 'episodes'
set ylabel 'metres in one 60 s episode'
set key bottom right
plot for [s=1:3] 'superball_curves.csv' using (strcol(1) eq "text" && $2 == s ? $4 : 1/0):5 skip 1 with lines lw 2 title sprintf('0.65-1.1 m, 150 N, seed %d', s), \
     for [s=1:3] 'superball_curves.csv' using (strcol(1) eq "500n" && $2 == s ? $4 : 1/0):5 skip 1 with lines dt 2 title sprintf('0.6-1.1 m, 500 N, seed %d', s), \
     for [s=1:3] 'superball_curves.csv' using (strcol(1) eq "hills" && $2 == s ? $4 : 1/0):5 skip 1 with lines dt 3 title sprintf('hills, seed %d', s)
GP
  if command -v gnuplot > /dev/null; then (cd "$out" && gnuplot superball_curves.gp); fi
  echo "wrote $out/superball_curves.csv (and .png)"
}

steps=("$@")
[ ${#steps[@]} -eq 0 ] && steps=(main seeds variants trials summary)
for step in "${steps[@]}"; do
  case "$step" in
    main) main_run ;;
    seeds) seed_runs ;;
    variants) variant_runs ;;
    superball) superball_runs ;;
    superball_hills) superball_hills_runs ;;
    superball_energy) superball_energy_runs ;;
    superball_summary) superball_summary ;;
    trials) trial_runs ;;
    summary) summary ;;
    *) echo "unknown step '$step' (main, seeds, variants, superball, superball_hills, superball_energy, superball_summary, trials, summary)" >&2; exit 2 ;;
  esac
done
