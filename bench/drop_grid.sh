#!/usr/bin/env bash
# The single-part figures of issue [3/7] over several drops and plan seeds, with their spread.
#   bench/drop_grid.sh [BUILD_DIR] [OUT_DIR] [-- extra fitgrasp plan options]
# Runs bench/single_object_eval.sh once per (scene seed, plan seed): SCENE_SEEDS (default
# "11 14 15 17", the drops near the bin's middle; 12, 13 and 16 lie beside a wall or toward a
# corner) times PLAN_SEEDS (default "1 2 3"). SCENE_SEEDS="20 22" are two more middle drops
# (parts 67-99 mm from the walls) that no planner setting was tuned on: the default grid's
# drops were, over many changes, so check a change on these before keeping it
# (docs/planner.md, thirty-ninth Measured entry). TOOLSET=1 and GRIPPER=PATH pass through. Each
# run's table goes to OUT_DIR/sS_pP.txt; the scenes are made once per scene seed (OUT_DIR/sS).
# Prints one line per run (parts with >= 10 grasps of 40, grasps passing fitgrasp-eval, the
# top-ranked grasp passing, whether the issue's target holds: >= 90 % of the parts with >= 10
# grasps and >= 90 % of the grasps passing), then per scene seed and over all runs the mean
# part count, the pooled share passing and its range over the plan seeds, and the parts short of
# 10 grasps on at least half of the runs (what holds the part count down). A single run moves by
# several percent with the plan seed alone (docs/planner.md, thirty-second Measured entry):
# compare changes over the grid, not one run.
set -euo pipefail
build="${1:-build}"
out="${2:-/tmp/fitgrasp-drops}"
shift $(( $# >= 2 ? 2 : $# )) || true
[ "${1:-}" = "--" ] && shift
extra=("$@")
root="$(cd "$(dirname "$0")/.." && pwd)"
scene_seeds="${SCENE_SEEDS:-11 14 15 17}"
plan_seeds="${PLAN_SEEDS:-1 2 3}"
for seed in $scene_seeds $plan_seeds; do
  if ! [[ "$seed" =~ ^[0-9]+$ ]]; then
    echo "drop_grid: seeds must be non-negative integers, got '$seed'" >&2
    exit 2
  fi
done
mkdir -p "$out"
summary="$out/runs.tsv"
printf 'scene_seed\tplan_seed\tparts_ok\tparts\tpassed\tplanned\ttop1\twith_grasps\n' > "$summary"
printf '%-6s %-5s %9s %11s %8s %8s  %s\n' scene plan parts passing share top1 target
for s in $scene_seeds; do
  for p in $plan_seeds; do
    log="$out/s${s}_p${p}.txt"
    SCENE_SEED="$s" bash "$root/bench/single_object_eval.sh" "$build" "$out/s$s" -- \
      --seed "$p" ${extra[@]+"${extra[@]}"} > "$log"
    # One row of runs.tsv, and the run's line on stdout.
    python3 - "$log" "$s" "$p" "$summary" <<'EOF'
import re, sys
log, s, p, summary = sys.argv[1:]
text = open(log).read()
totals = [re.search(pattern, text) for pattern in (r"collision-free grasps: (\d+) / (\d+)",
                                                   r"passing fitgrasp-eval: (\d+) / (\d+)",
                                                   r"top-ranked grasp passes: (\d+) of (\d+)")]
if not all(totals):
    sys.exit("drop_grid: no totals in " + log)
ok, n, passed, planned, top, wg = (int(v) for m in totals for v in m.groups())
with open(summary, "a") as f:
    print("\t".join(map(str, [s, p, ok, n, passed, planned, top, wg])), file=f)
share = passed / planned if planned else 0.0
target = "holds" if ok >= 0.9 * n and share >= 0.9 else "no"
print(f"{int(s):<6d} {int(p):<5d} {ok:4d} / {n:<2d} {passed:4d} / {planned:<4d} {100 * share:6.1f} % "
      f"{top:3d} / {wg:<3d} {target}")
EOF
  done
done
python3 - "$summary" "$out" <<'EOF'
import collections, os, sys
rows = [list(map(int, line.split("\t"))) for line in open(sys.argv[1]).read().splitlines()[1:]]
groups = collections.OrderedDict()
for r in rows:
    groups.setdefault(r[0], []).append(r)
groups["all"] = rows
print()
print(f"{'scene':<6} {'runs':>4} {'mean parts':>10} {'passing (pooled)':>22} {'range over plan seeds':>22}")
for key, rs in groups.items():
    parts = sum(r[2] for r in rs) / len(rs)
    passed = sum(r[4] for r in rs)
    planned = sum(r[5] for r in rs)
    # Runs that planned no grasp have no share; a group of only those has no range.
    shares = [100 * r[4] / r[5] for r in rs if r[5]]
    spread = f"{min(shares):>10.1f} - {max(shares):.1f} %" if shares else f"{'-':>10}"
    print(f"{key!s:<6} {len(rs):>4d} {parts:>10.2f} {passed:>8d} / {planned:<5d} {100 * passed / max(planned, 1):5.1f} % "
          f"{spread}")
# Parts short of 10 grasps on at least half of the runs: what keeps the part count down.
short = collections.defaultdict(list)
for s, p, *_ in rows:
    for line in open(os.path.join(sys.argv[2], f"s{s}_p{p}.txt")).read().splitlines()[1:]:
        f = line.split()
        if len(f) == 7 and f[2].isdigit():
            short[f[0]].append((int(f[2]), int(f[3])))
often = [(part, runs) for part, runs in short.items()
         if sum(planned < 10 for planned, _ in runs) * 2 >= len(rows)]
if often:
    print()
    print("short of 10 grasps on at least half of the runs (planned (passing) per run):")
    for part, runs in often:
        print(f"  {part:<28s} " + " ".join(f"{a}({b})" for a, b in runs))
EOF
