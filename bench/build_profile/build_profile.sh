#!/usr/bin/env bash
# The build profile (docs/benchmarks.md, "Build time"): builds a fresh clone of HEAD (or of
# REV) the way scripts/setup.sh does, every compile and link timed, and writes
#   OUT/files.csv    one row per compiled file or linked target: wall_s, cpu_s, output
#   OUT/targets.csv  per CMake target: files, cpu_s, the share of the build
#   OUT/summary.txt  configure and build wall time, CPU time in all, the 15 largest targets
# Usage: bench/build_profile/build_profile.sh [--rev REV] [--out DIR] [-- CMAKE_ARGS...]
# (about 10 minutes on 2 cores; the packages of scripts/debian-packages.txt must be there)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
rev=HEAD
out="$root/runs/build_profile"
while (($#)); do
  case "$1" in
    --rev) rev="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --) shift; break ;;
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
    *) echo "build_profile: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
mkdir -p "$out"
out="$(cd "$out" && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
git clone -q "$root" "$work/src"
git -C "$work/src" checkout -q "$rev"
web="components/viewer/web"
[ -d "$root/$web/node_modules" ] && cp -r "$root/$web/node_modules" "$work/src/$web/"
launcher="$root/bench/build_profile/time_command.sh"
export ICOSA_BUILD_PROFILE_LOG="$out/files.log"
rm -f "$ICOSA_BUILD_PROFILE_LOG"
# The build type that revision's setup.sh asks for ("RelWithDebInfo" or "${ICOSA_BUILD_TYPE:-Release}").
build_type="$(grep -o 'CMAKE_BUILD_TYPE=[^ ]*' "$work/src/scripts/setup.sh" | head -1 |
  sed 's/.*[=-]\([A-Za-z]*\)[}"]*$/\1/')"
t0=$(date +%s.%N)
cmake -S "$work/src" -B "$work/build" -DCMAKE_BUILD_TYPE="${build_type:-RelWithDebInfo}" \
  -DCMAKE_CXX_COMPILER_LAUNCHER="$launcher" -DCMAKE_C_COMPILER_LAUNCHER="$launcher" \
  -DCMAKE_CXX_LINKER_LAUNCHER="$launcher" -DCMAKE_C_LINKER_LAUNCHER="$launcher" "$@" > "$out/configure.log"
t1=$(date +%s.%N)
echo "build_profile: building $(git -C "$work/src" log --oneline -1) in $work/build"
cmake --build "$work/build" -j "${ICOSA_JOBS:-2}" > "$out/build.log"
t2=$(date +%s.%N)
{
  echo "wall_s,cpu_s,output"
  sed "s|$work/build/||; s| |,|; s| |,|" "$ICOSA_BUILD_PROFILE_LOG"
} > "$out/files.csv"
awk -F, 'NR > 1 { target = $3; sub(/.*CMakeFiles\//, "", target); sub(/\.dir\/.*/, "", target);
                  if ($3 !~ /CMakeFiles\//) { target = $3; sub(/.*\//, "", target); target = target " (link)" }
                  cpu[target] += $2; files[target]++; total += $2 }
     END { print "target,files,cpu_s,share"
           for (t in cpu) printf "%s,%d,%.1f,%.3f\n", t, files[t], cpu[t], cpu[t] / total }' \
  "$out/files.csv" | sort -t, -k3 -rn > "$out/targets.csv"
{
  echo "revision: $(git -C "$work/src" log --oneline -1)"
  echo "build type: ${build_type:-RelWithDebInfo}, jobs: ${ICOSA_JOBS:-2}"
  printf "configure: %.0f s wall\n" "$(echo "$t1 - $t0" | bc)"
  printf "build: %.0f s wall\n" "$(echo "$t2 - $t1" | bc)"
  awk -F, 'NR > 1 { c += $2; if ($3 ~ /\.o$/) { n++; cc += $2 } else { l++; lc += $2 } }
       END { printf "cpu: %.0f s in all; %d compiles %.0f s, %d links %.0f s\n", c, n, cc, l, lc }' \
    "$out/files.csv"
  echo "largest targets (cpu_s):"
  head -16 "$out/targets.csv" | tail -15 | awk -F, '{ printf "  %-40s %6.1f  %4.1f %%\n", $1, $3, 100 * $4 }'
} | tee "$out/summary.txt"
