#!/usr/bin/env bash
# The main job: install what is missing, build, and run the POI mission
# (config/missions/poi_mission.yaml): six simulated SUPERballs observe eight points of
# interest around obstacles (HELM coordinator, OMPL router, flop-and-roll locomotion, Simbody
# world, mission scorer, all on one DDS domain). It ends with the world (120 s of sim time,
# about 20-40 s of wall time on 2 cores) and writes runs/poi_mission/summary.json and
# summary.png. Extra arguments go to `icosa run`.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
cd "$root"
"${ICOSA_BUILD_DIR:-$root/build}/apps/cli/icosa" run config/missions/poi_mission.yaml --duration 600 "$@"
echo "demo: POIs observed and paths in runs/poi_mission/summary.json, the picture in runs/poi_mission/summary.png"
