#!/usr/bin/env bash
# Fails when a C++ file of ours is not clang-format clean (.clang-format at the top).
set -euo pipefail
cd "$(dirname "$0")/.."
if ! command -v clang-format >/dev/null 2>&1; then
  echo "check-format: clang-format not found, skipping" >&2
  exit 0
fi
mapfile -t files < <(git ls-files '*.h' '*.cc' 2>/dev/null)
if [ ${#files[@]} -eq 0 ]; then exit 0; fi
if ! clang-format --dry-run --Werror "${files[@]}" 2>/tmp/fitgrasp-format.log; then
  head -40 /tmp/fitgrasp-format.log >&2
  echo "check-format: run 'clang-format -i' on the files above" >&2
  exit 1
fi
