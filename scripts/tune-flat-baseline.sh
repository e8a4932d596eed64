#!/usr/bin/env bash
# The flat learners' step size swept on the Table 6.2 settings (12/12 uniform, 24/24
# concentrated), alpha 0.02 / 0.05 / 0.2 beside the files' 0.1, for flat-D/G/L with the
# files' seeds: the tuning HELM's files already had (docs/results.md, "Table 6.2 before and
# after the HELM fixes"). Writes runs/chapter6/flat_tuning/<setting>_alpha<A>/ (about 6 min
# on 2 cores). Finished runs are kept: running it again resumes.
# Usage: scripts/tune-flat-baseline.sh   (after scripts/setup.sh)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
icosa="${ICOSA:-${ICOSA_BUILD_DIR:-$root/build}/apps/cli/icosa}"
cd "$root"
for f in uniform_12x12 concentrated_24x24; do
  for a in 0.02 0.05 0.2; do
    out="runs/chapter6/flat_tuning/${f}_alpha$a"
    mkdir -p "$out"
    sed -e "s/^  variants: .*/  variants: [flat-D, flat-G, flat-L]/" \
        -e "s/^  flat_alpha: .*/  flat_alpha: $a/" \
        "config/experiments/table6_2/$f.yaml" > "$out/experiment_file.yaml"
    "$icosa" learn coordinate "$out/experiment_file.yaml" --out "$out"
    grep -E "final_pois_observed" "$out/summary.csv"
  done
done
