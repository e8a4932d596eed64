#!/usr/bin/env bash
# Reproduces the learned-rolling results of dissertation chapters 3-4 (docs/results.md) into
# runs/chapter4/:
#   openloop_roll/        the chapter 4 run: n = 5, t = 4 s, 60 s episodes, 10,000 episodes
#   fitness/F_seedS/      Figure 3.1: fitness F in {historical_average, lenient, standard,
#                         hall_of_fame}, seeds 1-3, reduced budget (chapter4/reduced_roll.yaml)
#   period/tT/, complexity/nN/   Figures 4.4 / 4.5 at the reduced budget, seed 1
#   analysis/...          icosa policy analyze of the best policies (4.4-4.5, robustness)
#   fitness_summary.csv, sweeps.csv   the tables of docs/results.md
# Every run checkpoints each generation: running the script again resumes where it stopped.
# Usage: scripts/reproduce-chapter4.sh [main|fitness|sweeps|analysis|summary]...  (default all)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
icosa="${ICOSA_BUILD_DIR:-$root/build}/apps/icosa/icosa"
out="$root/runs/chapter4"
base="$root/config/experiments/chapter4/reduced_roll.yaml"
cd "$root"
mkdir -p "$out/variants"

# variant NAME KEY=VALUE...: the base file with those keys replaced, as runs/chapter4/variants/NAME.yaml
variant() {
  local name="$1"; shift
  local file="$out/variants/$name.yaml"
  cp "$base" "$file.tmp"
  for pair in "$@"; do
    sed -i "s|^${pair%%=*}:.*|${pair%%=*}: ${pair#*=}|" "$file.tmp"
  done
  mv "$file.tmp" "$file"
  echo "$file"
}

learn() {  # learn FILE DIR
  "$icosa" learn roll "$1" --out "$2" --resume
}

main_run() { learn config/experiments/openloop_roll.yaml "$out/openloop_roll"; }

fitness_runs() {
  for seed in 1 2 3; do
    for fitness in historical_average lenient standard hall_of_fame; do
      learn "$(variant "${fitness}_seed$seed" fitness=$fitness seed=$seed)" \
        "$out/fitness/${fitness}_seed$seed"
    done
  done
}

sweep_runs() {
  for t in 3 5 6 7; do learn "$(variant "period_t$t" period_s=$t)" "$out/period/t$t"; done
  for n in 2 3 7 9; do learn "$(variant "complexity_n$n" complexity=$n)" "$out/complexity/n$n"; done
}

analysis_runs() {
  "$icosa" policy analyze "$out/openloop_roll/best_policy.yaml" --time 60 --out "$out/analysis/openloop_roll"
  for seed in 1 2 3; do
    for fitness in historical_average lenient; do
      "$icosa" policy analyze "$out/fitness/${fitness}_seed$seed/best_policy.yaml" --time 20 \
        --out "$out/analysis/${fitness}_seed$seed"
    done
  done
}

# The last generation's row of a curve.csv (generation,episodes,best_m,mean_m,...).
last_row() { tail -n 1 "$1"; }

summary() {
  {
    echo "fitness,seed,generations,episodes,last_best_m,last_mean_m,mean_of_means_last5_m,best_so_far_m"
    for fitness in historical_average lenient standard hall_of_fame; do
      for seed in 1 2 3; do
        local curve="$out/fitness/${fitness}_seed$seed/curve.csv"
        [ -f "$curve" ] || continue
        awk -F, -v f="$fitness" -v s="$seed" 'NR > 1 { g[NR] = $4; n = NR; row = $0 }
          END { split(row, r, ","); m = 0; k = 0
                for (i = n; i > n - 5 && i > 1; i--) { m += g[i]; k++ }
                printf "%s,%s,%s,%s,%s,%s,%.4f,%s\n", f, s, r[1], r[2], r[3], r[4], m / k, r[6] }' "$curve"
      done
    done
  } > "$out/fitness_summary.csv"
  {
    echo "sweep,value,last_best_m,last_mean_m,best_so_far_m"
    local t4="$out/fitness/historical_average_seed1/curve.csv"
    for t in 3 4 5 6 7; do
      local curve="$out/period/t$t/curve.csv"; [ "$t" = 4 ] && curve="$t4"
      [ -f "$curve" ] && last_row "$curve" | awk -F, -v t="$t" '{ print "period_s," t "," $3 "," $4 "," $6 }'
    done
    for n in 2 3 5 7 9; do
      local curve="$out/complexity/n$n/curve.csv"; [ "$n" = 5 ] && curve="$t4"
      [ -f "$curve" ] && last_row "$curve" | awk -F, -v n="$n" '{ print "complexity," n "," $3 "," $4 "," $6 }'
    done
  } > "$out/sweeps.csv"
  echo "wrote $out/fitness_summary.csv and $out/sweeps.csv"
}

steps=("$@")
[ ${#steps[@]} -eq 0 ] && steps=(main fitness sweeps analysis summary)
for step in "${steps[@]}"; do
  case "$step" in
    main) main_run ;;
    fitness) fitness_runs ;;
    sweeps) sweep_runs ;;
    analysis) analysis_runs ;;
    summary) summary ;;
    *) echo "unknown step '$step' (main, fitness, sweeps, analysis, summary)" >&2; exit 2 ;;
  esac
done
