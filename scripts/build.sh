#!/usr/bin/env bash
# Configures (once) and builds fitgrasp with Ninja and ccache on both cores.
#   scripts/build.sh [BUILD_DIR] [extra cmake -D args...]
# BUILD_DIR defaults to ./build. Installs the Debian packages first if any is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
BUILD_DIR="${1:-build}"
shift || true
JOBS="${FITGRASP_JOBS:-2}"
export CCACHE_DIR="${CCACHE_DIR:-$PWD/.cache/ccache}"
if [ ! -f "$BUILD_DIR/build.ninja" ]; then
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
elif [ $# -gt 0 ]; then
  cmake -S . -B "$BUILD_DIR" "$@" >/dev/null
fi
cmake --build "$BUILD_DIR" -j "$JOBS"
