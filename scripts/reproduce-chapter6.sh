#!/usr/bin/env bash
# Reproduces the coordination results of dissertation chapter 6 (docs/results.md):
# Table 6.1 and Figure 6.4 (icosa ris), Figures 6.3 / 6.5 / 6.6 (RIS experiments) and
# Figures 6.11-6.14 with Table 6.2 (HELM and flat learners), into runs/chapter6/.
# Finished runs are kept: running it again resumes (see docs/coordination.md).
# Usage: scripts/reproduce-chapter6.sh [--fresh]   (after scripts/setup.sh)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
icosa="${ICOSA_BUILD_DIR:-$root/build}/apps/cli/icosa"
out="$root/runs/chapter6"
cd "$root"
"$icosa" ris bar --out "$out/table6_1"
for seed in 1 2 3 4; do
  "$icosa" ris multirobot --layout uniform --pois 40 --seed "$seed" --out "$out/fig6_4/seed$seed"
done
for file in bar_ris abstract_ris stochastic_ris; do
  "$icosa" learn coordinate "config/experiments/$file.yaml" --out "$out/$file" "$@"
done
started=$(date +%s)
for file in config/experiments/table6_2/*.yaml; do
  "$icosa" learn coordinate "$file" --out "$out/table6_2/$(basename "$file" .yaml)" "$@"
done
echo "Table 6.2 experiments: $(( $(date +%s) - started )) s"
