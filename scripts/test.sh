#!/usr/bin/env bash
# Install what is missing, build, and run the whole test suite (CTest, two
# at a time; every DDS test binary has its own domain id).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${ICOSA_BUILD_DIR:-$root/build}"
"$root/scripts/setup.sh"
ctest --test-dir "$build_dir" -j "${ICOSA_JOBS:-2}" --output-on-failure
