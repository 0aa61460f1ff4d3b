#!/usr/bin/env bash
# The test command: installs what is missing, builds, and runs the whole test suite.
#   scripts/test.sh            # everything (what CI runs)
#   scripts/test.sh -R isf     # extra arguments go to ctest
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh build
bash scripts/check-format.sh
cd build
ctest --output-on-failure -j "${FITGRASP_JOBS:-2}" "$@"
