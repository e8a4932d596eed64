#!/usr/bin/env bash
# Installs the Debian packages icosa needs (only those missing: fast when
# nothing is), then configures and builds everything into build/ (or
# $ICOSA_BUILD_DIR). Idempotent. Run as root, or with sudo available.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${ICOSA_BUILD_DIR:-$root/build}"
jobs="${ICOSA_JOBS:-2}"

mapfile -t packages < <(sed -e 's/#.*//' -e '/^[[:space:]]*$/d' "$root/scripts/debian-packages.txt")
missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
if ((${#missing[@]} > 0)); then
  echo "setup: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all ${#packages[@]} Debian packages present"
fi

# The viewer page's npm packages (three.js), pinned by its package-lock.json. npm comes with
# Node (Debian's `npm` package when no Node is installed).
if ! command -v npm > /dev/null; then
  echo "setup: installing npm"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends npm
fi
web="$root/components/viewer/web"
if [ ! -f "$web/node_modules/three/build/three.module.js" ] ||
   [ "$web/package-lock.json" -nt "$web/node_modules/.package-lock.json" ]; then
  echo "setup: npm ci in components/viewer/web"
  npm ci --prefix "$web" --no-audit --no-fund --loglevel=error
fi

cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE="${ICOSA_BUILD_TYPE:-Release}" > /dev/null
echo "setup: building in $build_dir with $jobs jobs"
cmake --build "$build_dir" -j "$jobs"
