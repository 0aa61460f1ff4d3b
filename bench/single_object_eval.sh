#!/usr/bin/env bash
# Issue [3/7] "must show": every library part alone in the bin -> fitgrasp plan -> fitgrasp-eval.
#   bench/single_object_eval.sh [BUILD_DIR] [OUT_DIR] [-- extra fitgrasp plan options]
# Prints one line per part (grasps planned, grasps passing the ground-truth evaluation, whether
# the top-ranked one does) and the totals the issue asks for: parts with >= 10 collision-free
# grasps, share of grasps that pass; then in how many parts the top-ranked grasp passes.
# Each part is planned and evaluated with the shipped gripper made for it (the library's
# "gripper", one of grippers/*); GRIPPER=PATH uses one gripper for all, and TOOLSET=1 plans
# every part with all ten shipped grippers as one tool set (`--gripper a,b,...`: each plans, one
# ranked list; fitgrasp-eval judges each grasp with the gripper its line names). Each part is dropped
# into the bin by the simulator with seed SCENE_SEED (default 11, the scenes every figure in
# docs/planner.md was measured on); another SCENE_SEED places the parts differently, to see how
# far the figures hold beyond those placements. One seed drops every part at about the same
# spot: 11 near the middle (part centres 73-99 mm from the nearest inner wall), 12 beside the
# long -y wall (15-64 mm), 13 toward the (-x, -y) corner (35-72 mm), 14 and 15 near the middle
# again (68-88 and 40-81 mm), 16 beside the +x wall (14-55 mm) and 17 near the middle
# again (71-93 mm; 14-17 first measured 2026-12-24); the rest poses differ too
# (on seed 12 the bearing ring, gears, V-pulley, pipe coupling and round spacer stand on their
# rims). The wall_mm column is that distance. A scene folder whose scene.json names another
# seed is made anew.
set -euo pipefail
build="${1:-build}"
out="${2:-/tmp/fitgrasp-single}"
shift $(( $# >= 2 ? 2 : $# )) || true
[ "${1:-}" = "--" ] && shift
extra=("$@")
sim="$build/tools/fitgrasp-sim"
plan="$build/tools/fitgrasp"
eval="$build/tools/fitgrasp-eval"
mkdir -p "$out"
# PARTS="id1 id2 ..." restricts the run to those library parts.
root="$(cd "$(dirname "$0")/.." && pwd)"
source "$root/bench/part_scene.sh"
scene_seed="${SCENE_SEED:-11}"
library="$("$sim" --list-objects --json)"
ids="${PARTS:-$(python3 -c 'import json,sys; print(" ".join(json.loads(l)["id"] for l in sys.stdin if l.strip()))' <<< "$library")}"
total_parts=0; parts_ok=0; total_grasps=0; total_pass=0; with_grasps=0; top_total=0
printf '%-28s %-9s %7s %7s %5s %9s %7s\n' part gripper planned passed top1 plan_ms wall_mm
for id in $ids; do
  dir="$out/$id"
  part_scene "$sim" "$dir" "$id" "$scene_seed"
  if [ -n "${TOOLSET:-}" ]; then
    gripper=default,flat_pad,thin_pad,narrow_pad,bore,small_bore,washer,pin,plate,bar
  else
    gripper="${GRIPPER:-$root/grippers/$(python3 -c 'import json,sys; print(next(o["gripper"] for o in map(json.loads, sys.stdin) if o["id"] == sys.argv[1]))' "$id" <<< "$library")}"
  fi
  "$plan" plan --scene "$dir" --gripper "$gripper" --json --quiet ${extra[@]+"${extra[@]}"} > "$dir/grasps.jsonl"
  planned=$(grep -c '"position"' "$dir/grasps.jsonl" || true)
  # The part's centre to the nearest inner bin wall, mm.
  wall_mm=$(python3 -c '
import json,sys
s=json.load(open(sys.argv[1])); p=s["objects"][0]["X_WO"]["position"]; b=s["bin"]["inner_size"]
print(round(1e3*min(b[0]/2-abs(p[0]), b[1]/2-abs(p[1]))))' "$dir/scene.json")
  ms=$(tail -1 "$dir/grasps.jsonl" | python3 -c 'import json,sys; print(int(json.load(sys.stdin)["summary"]["plan_ms"]))')
  passed=0; top="-"
  if [ "$planned" -gt 0 ]; then
    read -r passed top < <("$eval" --scene "$dir" --grasps "$dir/grasps.jsonl" --gripper "$gripper" --json | python3 -c '
import json,sys
ok=[]
for line in sys.stdin:
    o=json.loads(line)
    if "summary" not in o: ok.append(bool(o.get("success")))
print(sum(ok), "yes" if ok and ok[0] else "no")')
    with_grasps=$((with_grasps+1))
    [ "$top" = yes ] && top_total=$((top_total+1))
  fi
  printf '%-28s %-9s %7d %7d %5s %9d %7d\n' "$id" "$([ -n "${TOOLSET:-}" ] && echo tool_set || basename "$gripper")" "$planned" "$passed" "$top" "$ms" "$wall_mm"
  total_parts=$((total_parts+1)); total_grasps=$((total_grasps+planned)); total_pass=$((total_pass+passed))
  [ "$planned" -ge 10 ] && parts_ok=$((parts_ok+1))
done
echo "parts with >= 10 collision-free grasps: $parts_ok / $total_parts"
echo "grasps passing fitgrasp-eval: $total_pass / $total_grasps"
echo "top-ranked grasp passes: $top_total of $with_grasps parts with a grasp"
