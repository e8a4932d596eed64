#!/usr/bin/env bash
# The POI mission's results (docs/results.md, "The POI mission"): POIs observed over time in
# the Simbody mission (config/missions/poi_mission.yaml) for seeds 1-3 (the router's and the
# coordinator's seeds; the world is deterministic), beside what the abstraction predicts
# (config/missions/poi_mission_abstract.yaml: the rolling world the HELM policy learned on,
# same seeds). Writes runs/missions/<variant>_seed<N>/ (summary.json, summary_timeline.csv,
# summary.png), runs/missions/missions.csv (one row per run) and runs/missions/pois_over_time.png.
# Usage: scripts/reproduce-missions.sh   (after scripts/setup.sh; about 2 min on 2 cores)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
icosa="${ICOSA:-${ICOSA_BUILD_DIR:-$root/build}/apps/cli/icosa}"
out="$root/runs/missions"
cd "$root"
mkdir -p "$out"
echo "variant,seed,pois_observed_at_end,pois_ever_observed,mean_pois_observed,replans,distance_m" > "$out/missions.csv"
# poi_mission_truth: the Simbody mission on the ground-truth state (--state ground_truth).
for variant in poi_mission poi_mission_truth poi_mission_abstract; do
  file="${variant%_truth}"
  state=()
  [[ "$variant" == *_truth ]] && state=(--state ground_truth)
  for seed in 1 2 3; do
    dir="$out/${variant}_seed$seed"
    mkdir -p "$dir"
    # The shipped file with its seeds and output paths changed (the coordinator's tie
    # breaking, the router's sampling).
    sed -e "s|runs/$file/|$dir/|g" \
        -e "s|      decision_period_s: 10|      decision_period_s: 10\n      seed: $seed|" \
        -e "s|      seed: 1$|      seed: $seed|" \
        "config/missions/$file.yaml" > "$dir/mission.yaml"
    echo "== $variant seed $seed"
    "$icosa" run "$dir/mission.yaml" --duration 900 "${state[@]}" > "$dir/run.log" 2>&1
    timeline="$dir/summary_timeline.csv"
    awk -F, -v v="$variant" -v s="$seed" 'NR > 1 { n++; sum += $2; last = $2; ever = $3 }
      END { printf "%s,%s,%d,%d,%.2f", v, s, last, ever, sum / n }' "$timeline" >> "$out/missions.csv"
    replans=$(grep -m1 '"replans"' "$dir/summary.json" | tr -dc '0-9')
    distance=$(grep -m1 '"distance_m"' "$dir/summary.json" | sed 's/.*: //; s/,//')
    echo ",$replans,$distance" >> "$out/missions.csv"
  done
done
cat "$out/missions.csv"
if command -v gnuplot > /dev/null; then
  cd "$out"
  gnuplot <<'PLOT'
set terminal pngcairo size 900,500 font 'sans,10'
set output 'pois_over_time.png'
set title 'POIs observed (of 8) over time: Simbody mission vs the abstraction, seeds 1-3'
set xlabel 'sim time [s]'
set ylabel 'POIs observed'
set yrange [0:8.5]
set key outside right top
set datafile separator ','
plot for [s=1:3] sprintf('poi_mission_seed%d/summary_timeline.csv', s) using 1:2 every ::1 with steps lw 2 lc rgb '#1f77b4' dt s title sprintf('Simbody on estimates, seed %d', s), \
     for [s=1:3] sprintf('poi_mission_truth_seed%d/summary_timeline.csv', s) using 1:2 every ::1 with steps lw 2 lc rgb '#2ca02c' dt s title sprintf('Simbody on the truth, seed %d', s), \
     for [s=1:3] sprintf('poi_mission_abstract_seed%d/summary_timeline.csv', s) using 1:2 every ::1 with steps lw 2 lc rgb '#ff7f0e' dt s title sprintf('abstraction, seed %d', s)
PLOT
  echo "wrote $out/pois_over_time.png"
fi
