#!/usr/bin/env bash
# A compiler/linker launcher (CMAKE_<LANG>_COMPILER_LAUNCHER, CMAKE_CXX_LINKER_LAUNCHER): runs
# the command and appends "wall_s cpu_s output" to $ICOSA_BUILD_PROFILE_LOG. CPU time (user +
# system of the command) is what the profile compares: it moves little when other work shares
# the cores, where wall time does.
start=$(date +%s.%N)
TIMEFORMAT='%U %S'
times=$(mktemp)
{ time "$@" 2>&3; } 3>&2 2> "$times"
status=$?
end=$(date +%s.%N)
read -r user system < "$times"
rm -f "$times"
output=""
previous=""
for argument in "$@"; do
  [ "$previous" = "-o" ] && output="$argument"
  previous="$argument"
done
echo "$(echo "$end - $start" | bc) $(echo "${user:-0} + ${system:-0}" | bc) $PWD/$output" \
  >> "${ICOSA_BUILD_PROFILE_LOG:-/dev/null}"
exit $status
