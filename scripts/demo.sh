#!/usr/bin/env bash
# The main job on the shipped defaults: builds (installing packages on first use), then plans
# grasps with the default gripper on the bundled simulated bin (data/demo/scene), prints them
# best first, draws them over the depth view, and scores them against the scene's ground truth.
#   scripts/demo.sh [extra fitgrasp plan options, e.g. --max-grasps 5 --seed 3]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh build >/dev/null
out=build/demo
mkdir -p "$out"
build/tools/fitgrasp plan --scene data/demo/scene --render "$out/grasps.png" "$@"
build/tools/fitgrasp plan --scene data/demo/scene --json --quiet "$@" > "$out/grasps.jsonl"
echo
echo "ground-truth check of the same grasps (fitgrasp-eval):"
build/tools/fitgrasp-eval --scene data/demo/scene --grasps "$out/grasps.jsonl" |
  sed -n '/^summary/,$p'
echo
echo "picture: $out/grasps.png   grasps as JSON lines: $out/grasps.jsonl"
