#!/usr/bin/env bash
# The main job on the shipped defaults: builds (installing packages on first use), starts
# fitgrasp-server with the shipped config on a free local port, plans grasps through it with the
# default gripper on the bundled simulated bin (data/demo/scene), prints them best first, draws
# them over the depth view, scores them against the scene's ground truth, and stops the server.
#   scripts/demo.sh [extra fitgrasp plan options, e.g. --max-grasps 5 --seed 3]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh build >/dev/null
out=build/demo
mkdir -p "$out"
rm -f "$out/server.ports"
build/server/fitgrasp-server --config deploy/fitgrasp-server.yaml --listen 127.0.0.1:0 \
  --metrics-listen off --port-file "$out/server.ports" 2> "$out/server.log" &
server_pid=$!
trap 'kill -TERM "$server_pid" 2>/dev/null || true; wait "$server_pid" 2>/dev/null || true' EXIT
for _ in $(seq 1 200); do [ -s "$out/server.ports" ] && break; sleep 0.05; done
[ -s "$out/server.ports" ] || { echo "fitgrasp-server did not start; see $out/server.log" >&2; exit 1; }
address="127.0.0.1:$(sed -n 's/^grpc_port=//p' "$out/server.ports")"
until build/server/fitgrasp-health --address "$address" --service fitgrasp.v1.GraspPlanner \
  >/dev/null 2>&1; do
  kill -0 "$server_pid" 2>/dev/null || { echo "fitgrasp-server exited; see $out/server.log" >&2; exit 1; }
  sleep 0.1
done
echo "fitgrasp-server ready on $address (log: $out/server.log)"
build/tools/fitgrasp plan --scene data/demo/scene --server "$address" --render "$out/grasps.png" "$@"
build/tools/fitgrasp plan --scene data/demo/scene --server "$address" --json --quiet "$@" \
  > "$out/grasps.jsonl"
echo
echo "ground-truth check of the same grasps (fitgrasp-eval):"
build/tools/fitgrasp-eval --scene data/demo/scene --grasps "$out/grasps.jsonl" |
  sed -n '/^summary/,$p'
echo
echo "picture: $out/grasps.png   grasps as JSON lines: $out/grasps.jsonl"
