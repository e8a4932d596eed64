#!/usr/bin/env bash
# Reproduces the learned-rolling results of dissertation chapters 3-4 (docs/results.md) into
# runs/chapter4/:
#   openloop_roll/        the chapter 4 run: n = 5, t = 4 s, 60 s episodes, 10,000 episodes
#   fitness/F_seedS/      Figure 3.1: fitness F in {historical_average, lenient, standard,
#                         hall_of_fame}, seeds 1-3, reduced budget (chapter4/reduced_roll.yaml)
#   period/tT/, complexity/nN/   Figures 4.4 / 4.5 at the reduced budget, seed 1
#   noise/F_seedS/        historical average and leniency learning with 10 % actuation noise
#   analysis/...          icosa policy analyze of the best policies (4.4-4.5, robustness)
#   fitness_summary.csv, fitness_curves.csv (+ .gp/.png), sweeps.csv (+ .gp/.png)
#                         the tables and figures of docs/results.md
# Every run checkpoints each generation: running the script again resumes where it stopped.
# Usage: scripts/reproduce-chapter4.sh [main|fitness|sweeps|noise|analysis|summary]...
#        (default: all of them, in that order)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# ICOSA: the executable to use (a copy keeps long runs going while the build tree relinks)
icosa="${ICOSA:-${ICOSA_BUILD_DIR:-$root/build}/apps/cli/icosa}"
out="$root/runs/chapter4"
base="$root/config/experiments/chapter4/reduced_roll.yaml"
cd "$root"
. "$root/scripts/experiment-variant.sh"
mkdir -p "$out/variants"

# variant NAME KEY=VALUE...: the base file with those keys replaced, as runs/chapter4/variants/NAME.yaml
variant() { experiment_variant "$base" "$out/variants" "$@"; }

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

noise_runs() {
  for seed in 1 2 3; do
    for fitness in historical_average lenient; do
      learn "$(variant "noisy_${fitness}_seed$seed" fitness=$fitness seed=$seed \
        "actuation_noise_percent=10")" "$out/noise/${fitness}_seed$seed"
    done
  done
}

analysis_runs() {
  "$icosa" policy analyze "$out/openloop_roll/best_policy.yaml" --time 60 --out "$out/analysis/openloop_roll"
  for seed in 1 2 3; do
    for fitness in historical_average lenient; do
      "$icosa" policy analyze "$out/fitness/${fitness}_seed$seed/best_policy.yaml" --time 20 \
        --out "$out/analysis/${fitness}_seed$seed"
      [ -f "$out/noise/${fitness}_seed$seed/best_policy.yaml" ] &&
        "$icosa" policy analyze "$out/noise/${fitness}_seed$seed/best_policy.yaml" --time 20 \
          --out "$out/analysis/noisy_${fitness}_seed$seed"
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
  # Figure 3.1: per generation, the mean over seeds of the best and the mean team.
  {
    echo "fitness,generation,episodes,seeds,best_m,mean_m"
    for fitness in historical_average lenient standard hall_of_fame; do
      cat "$out"/fitness/"${fitness}"_seed*/curve.csv 2>/dev/null | awk -F, -v f="$fitness" '
        $1 != "generation" { n[$1]++; e[$1] += $2; b[$1] += $3; m[$1] += $4; if ($1 > g) g = $1 }
        END { for (i = 1; i <= g; i++) if (n[i])
                printf "%s,%d,%.0f,%d,%.4f,%.4f\n", f, i, e[i] / n[i], n[i], b[i] / n[i], m[i] / n[i] }'
    done
  } > "$out/fitness_curves.csv"
  cat > "$out/fitness_curves.gp" <<'GP'
set terminal pngcairo size 1000,600
set output 'fitness_curves.png'
set datafile separator ','
set key top left
set xlabel 'episodes'
set ylabel 'distance in a 20 s episode (m), mean over seeds 1-3'
set title 'Figure 3.1: historical average against lenient, standard and hall of fame'
set termoption noenhanced
names = "historical_average lenient standard hall_of_fame"
plot for [i=1:4] 'fitness_curves.csv' using (strcol(1) eq word(names, i) ? $3 : NaN):5 \
       with linespoints lc i title word(names, i).' best team', \
     for [i=1:4] 'fitness_curves.csv' using (strcol(1) eq word(names, i) ? $3 : NaN):6 \
       with lines dt 2 lw 2 lc i title word(names, i).' mean team'
GP
  cat > "$out/sweeps.gp" <<'GP'
set terminal pngcairo size 1000,450
set output 'sweeps.png'
set datafile separator ','
set multiplot layout 1,2
set ylabel 'best team of the last generation (m per 20 s)'
set xlabel 'period t (s), n = 5'
set title 'Figure 4.4 (reduced budget)'
plot 'sweeps.csv' using (strcol(1) eq 'period_s' ? $2 : NaN):3 with linespoints title 'best', \
     '' using (strcol(1) eq 'period_s' ? $2 : NaN):4 with linespoints title 'mean team'
set xlabel 'complexity n, t = 4 s'
set title 'Figure 4.5 (reduced budget)'
plot 'sweeps.csv' using (strcol(1) eq 'complexity' ? $2 : NaN):3 with linespoints title 'best', \
     '' using (strcol(1) eq 'complexity' ? $2 : NaN):4 with linespoints title 'mean team'
unset multiplot
GP
  if command -v gnuplot > /dev/null; then
    (cd "$out" && gnuplot fitness_curves.gp && gnuplot sweeps.gp)
  fi
  echo "wrote $out/fitness_summary.csv, fitness_curves.csv, sweeps.csv (and their .png)"
}

steps=("$@")
[ ${#steps[@]} -eq 0 ] && steps=(main fitness sweeps noise analysis summary)
for step in "${steps[@]}"; do
  case "$step" in
    main) main_run ;;
    fitness) fitness_runs ;;
    sweeps) sweep_runs ;;
    noise) noise_runs ;;
    analysis) analysis_runs ;;
    summary) summary ;;
    *) echo "unknown step '$step' (main, fitness, sweeps, noise, analysis, summary)" >&2; exit 2 ;;
  esac
done
