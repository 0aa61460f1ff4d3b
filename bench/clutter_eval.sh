#!/usr/bin/env bash
# Issue [3/7] "must show", clutter: simulated bins of several library parts -> fitgrasp plan ->
# fitgrasp-eval, with one gripper for the whole bin (default: grippers/default).
#   bench/clutter_eval.sh [BUILD_DIR] [OUT_DIR] [-- extra fitgrasp plan options]
# Environment: CLUTTER=light|heavy (light), OBJECTS=N (4 for light, the simulator's 20-26 for
# heavy), SEEDS="1 2 3 4 5", GRIPPER=PATH (grippers/default; PATH,PATH,... plans with those
# grippers as one tool set), TOOLSET=1 (all ten shipped grippers as one tool set: each plans the
# bin, one ranked list; fitgrasp-eval judges each grasp with the gripper its line names).
# Prints one line per scene (grasps planned, passing the ground-truth evaluation, whether the
# top-ranked grasp passes) and the totals.
set -euo pipefail
build="${1:-build}"
out="${2:-/tmp/fitgrasp-clutter}"
shift $(( $# >= 2 ? 2 : $# )) || true
[ "${1:-}" = "--" ] && shift
extra=("$@")
root="$(cd "$(dirname "$0")/.." && pwd)"
clutter="${CLUTTER:-light}"
seeds="${SEEDS:-1 2 3 4 5}"
gripper="${GRIPPER:-$root/grippers/default}"
[ -n "${TOOLSET:-}" ] && gripper=default,flat_pad,thin_pad,narrow_pad,bore,small_bore,washer,pin,plate,bar
objects=()
if [ -n "${OBJECTS:-}" ]; then
  objects=(--objects "$OBJECTS")
elif [ "$clutter" = light ]; then
  objects=(--objects 4)
fi
mkdir -p "$out"
scenes=0; planned_total=0; passed_total=0; top_total=0; with_grasps=0
printf '%-12s %8s %7s %7s %6s %9s\n' scene objects planned passed top1 plan_ms
for seed in $seeds; do
  dir="$out/$clutter-$seed"
  [ -f "$dir/scene.json" ] ||
    "$build/tools/fitgrasp-sim" --out "$dir" --clutter "$clutter" ${objects[@]+"${objects[@]}"} \
      --seed "$seed" --quiet
  "$build/tools/fitgrasp" plan --scene "$dir" --gripper "$gripper" --json --quiet \
    ${extra[@]+"${extra[@]}"} > "$dir/grasps.jsonl"
  read -r n ms < <(python3 -c '
import json,sys
lines=[json.loads(l) for l in open(sys.argv[1]) if l.strip()]
print(sum(1 for o in lines if "position" in o), int(lines[-1]["summary"]["plan_ms"]))' \
    "$dir/grasps.jsonl")
  parts=$(python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["objects"]))' \
    "$dir/scene.json")
  passed=0; top="-"
  if [ "$n" -gt 0 ]; then
    read -r passed top < <("$build/tools/fitgrasp-eval" --scene "$dir" --grasps "$dir/grasps.jsonl" \
      --gripper "$gripper" --json | python3 -c '
import json,sys
ok=[]
for line in sys.stdin:
    o=json.loads(line)
    if "summary" not in o: ok.append(bool(o.get("success")))
print(sum(ok), "yes" if ok and ok[0] else "no")')
    with_grasps=$((with_grasps+1))
    [ "$top" = yes ] && top_total=$((top_total+1))
  fi
  printf '%-12s %8d %7d %7d %6s %9d\n' "$clutter-$seed" "$parts" "$n" "$passed" "$top" "$ms"
  scenes=$((scenes+1)); planned_total=$((planned_total+n)); passed_total=$((passed_total+passed))
done
echo "grasps passing fitgrasp-eval: $passed_total / $planned_total"
echo "top-ranked grasp passes: $top_total of $with_grasps scenes with a grasp ($scenes scenes)"
