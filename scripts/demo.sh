#!/usr/bin/env bash
# The main job: install what is missing, build, and run the demo mission
# (config/missions/demo.yaml) for 15 s; extra arguments go to `icosa run`.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
cd "$root"
exec "${ICOSA_BUILD_DIR:-$root/build}/apps/icosa/icosa" run config/missions/demo.yaml --duration 15 "$@"
