#!/usr/bin/env bash
# The main job on the shipped defaults: builds (installing packages on first use), then fits the
# default gripper to the bundled demo part and prints every fit.
#   scripts/demo.sh [extra fitgrasp fit options]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh build >/dev/null
exec build/tools/fitgrasp fit "$@"
