#!/usr/bin/env bash
# Every grasp a tool set finds on each single part, judged: the data for trying a ranking offline.
#   bench/candidate_pool.sh [BUILD_DIR] [OUT_DIR] [-- extra fitgrasp plan options]
# For each scene seed (SCENE_SEEDS, default "11 14 15 17": the drops near the bin's middle), plan
# seed (PLAN_SEEDS, default "1 2 3") and library part (PARTS restricts them), plans the part alone
# in the bin with the ten shipped grippers as one tool set twice, and judges every grasp with
# fitgrasp-eval:
#   OUT_DIR/sS/<part>/plan_pP.jsonl   the shipped plan (what bench/drop_grid.sh TOOLSET=1 scores)
#   OUT_DIR/sS/<part>/pool_pP.jsonl   up to 100 grasps and no second round (--max-grasps 100
#                                     --set short_list_isf_runs=0): each tool's full list
#   *.eval.jsonl                      fitgrasp-eval --json of each, one verdict per grasp
# Then bench/rank_pool.py OUT_DIR merges each tool's first 10 pool grasps as the tool set does,
# which reproduces the shipped plans, and scores other rankings and an oracle on the same
# candidates (docs/planner.md, thirty-eighth Measured entry). The scenes are those of
# bench/single_object_eval.sh with the same SCENE_SEED (made anew when scene.json names another).
# With --time-budget 10 on 2 cores a part and plan seed took 8 s beside a build and 10.5 s with
# two runs sharing the cores (2026-12-25): at 8 s the default grid's 480 part plans take an hour.
set -euo pipefail
build="${1:-build}"
out="${2:-/tmp/fitgrasp-pool}"
shift $(( $# >= 2 ? 2 : $# )) || true
[ "${1:-}" = "--" ] && shift
extra=("$@")
root="$(cd "$(dirname "$0")/.." && pwd)"
source "$root/bench/part_scene.sh"
sim="$build/tools/fitgrasp-sim"
plan="$build/tools/fitgrasp"
eval="$build/tools/fitgrasp-eval"
for tool in "$sim" "$plan" "$eval"; do
  if [ ! -x "$tool" ]; then
    echo "candidate_pool: $tool not found; build first (scripts/build.sh)" >&2
    exit 2
  fi
done
scene_seeds="${SCENE_SEEDS:-11 14 15 17}"
plan_seeds="${PLAN_SEEDS:-1 2 3}"
for seed in $scene_seeds $plan_seeds; do
  if ! [[ "$seed" =~ ^[0-9]+$ ]]; then
    echo "candidate_pool: seeds must be non-negative integers, got '$seed'" >&2
    exit 2
  fi
done
gripper=default,flat_pad,thin_pad,narrow_pad,bore,small_bore,washer,pin,plate,bar
ids="${PARTS:-$("$sim" --list-objects --json | python3 -c 'import json,sys; print(" ".join(json.loads(l)["id"] for l in sys.stdin if l.strip()))')}"
mkdir -p "$out"
n_ids=$(wc -w <<< "$ids")
for s in $scene_seeds; do
  done_parts=0
  for id in $ids; do
    dir="$out/s$s/$id"
    part_scene "$sim" "$dir" "$id" "$s"
    for p in $plan_seeds; do
      for kind in plan pool; do
        file="$dir/${kind}_p$p.jsonl"
        more=()
        [ "$kind" = pool ] && more=(--max-grasps 100 --set short_list_isf_runs=0)
        "$plan" plan --scene "$dir" --gripper "$gripper" --json --quiet --seed "$p" \
          ${extra[@]+"${extra[@]}"} ${more[@]+"${more[@]}"} > "$file"
        if grep -q '"position"' "$file"; then
          "$eval" --scene "$dir" --grasps "$file" --gripper "$gripper" --json > "${file%.jsonl}.eval.jsonl"
        else
          : > "${file%.jsonl}.eval.jsonl"
        fi
      done
    done
    done_parts=$((done_parts+1))
    echo "candidate_pool: scene seed $s: $done_parts / $n_ids parts" >&2
  done
done
python3 "$root/bench/rank_pool.py" "$out"
