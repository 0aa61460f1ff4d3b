#!/usr/bin/env python3
"""Rankings of a tool set's grasps tried offline on bench/candidate_pool.sh's output.

    python3 bench/rank_pool.py OUT_DIR

The tool set plans each gripper to max_grasps (10) and merges the lists, best first (clear
approach first, then score), cut to 10. A pool plan (--max-grasps 100, no second round) holds
each tool's first 10 grasps in the order it found them, so merging those again reproduces the
shipped plan whenever they are 10 or more; a part with fewer takes the shipped plan itself (its
second round finds more, and there is nothing to rank). Any other order of the same candidates
then shows what a different ranking would return. Per (scene seed, plan seed): parts with >= 10
grasps and grasps passing fitgrasp-eval, for the shipped plans, the reproduction, the score alone
(no clear approach first) and an oracle that puts the passing grasps first; then the totals and
on how many runs the issue's target holds (>= 90 % of the parts with >= 10 grasps, >= 90 % of
the grasps passing). Standard library only.
"""
import collections
import glob
import json
import os
import re
import sys

MAX_GRASPS = 10


def grasps_with_verdicts(plan_file):
    """The plan's grasps, each with 'ok' from its .eval.jsonl (absent verdict: not passing)."""
    grasps = []
    with open(plan_file) as f:
        for line in f:
            o = json.loads(line)
            if "position" in o:
                grasps.append(o)
    verdicts = {}
    eval_file = plan_file[: -len(".jsonl")] + ".eval.jsonl"
    if os.path.exists(eval_file):
        with open(eval_file) as f:
            for line in f:
                o = json.loads(line)
                if "index" in o:
                    verdicts[o["index"]] = bool(o.get("success"))
    for i, g in enumerate(grasps):
        g["ok"] = verdicts.get(i, False)
    return grasps


def first_per_tool(pool):
    """Each tool's first MAX_GRASPS grasps in the order it found them."""
    per_tool = collections.defaultdict(list)
    for i, g in enumerate(pool):
        per_tool[g.get("gripper", "")].append((g["found_after_ms"], g["seed_index"], i, g))
    out = []
    for found in per_tool.values():
        found.sort(key=lambda x: x[:3])
        out.extend(x[3] for x in found[:MAX_GRASPS])
    return out


RANKINGS = {
    "shipped order": lambda g: (not g["clear_approach"], -g["score"]),
    "score alone": lambda g: -g["score"],
    "oracle": lambda g: (not g["ok"], not g["clear_approach"], -g["score"]),
}


def part_plans(out_dir):
    """(run, shipped plan, merged pool candidates) per part plan under a candidate_pool.sh
    directory; run is (scene seed, plan seed)."""
    pattern = re.compile(r"s(\d+)/([^/]+)/plan_p(\d+)\.jsonl$")
    plan_files = sorted(glob.glob(os.path.join(out_dir, "s*", "*", "plan_p*.jsonl")))
    plan_files = [f for f in plan_files if not f.endswith(".eval.jsonl")]
    if not plan_files:
        sys.exit(f"{os.path.basename(sys.argv[0])}: no plan_p*.jsonl under {out_dir} "
                 "(run bench/candidate_pool.sh)")
    plans = []
    for plan_file in plan_files:
        m = pattern.search(plan_file)
        if not m:
            continue
        pool_file = plan_file.replace("/plan_p", "/pool_p")
        if not os.path.exists(pool_file):
            sys.exit(f"{os.path.basename(sys.argv[0])}: {pool_file} is missing")
        plans.append(((int(m.group(1)), int(m.group(3))), grasps_with_verdicts(plan_file),
                      first_per_tool(grasps_with_verdicts(pool_file))))
    return plans


def chosen(shipped, candidates, key):
    """The 10 grasps a ranking `key` returns (the shipped plan when the pool holds fewer)."""
    return sorted(candidates, key=key)[:MAX_GRASPS] if len(candidates) >= MAX_GRASPS else shipped


def tally(runs, n_parts):
    """Passing, total and runs holding the target (>= 90 % of n_parts with >= 10 grasps and >= 90 %
    passing) over runs {run: [parts with >= 10, passing, total]}."""
    ok = sum(r[1] for r in runs.values())
    total = sum(r[2] for r in runs.values())
    held = sum(r[0] >= 0.9 * n_parts and r[1] >= 0.9 * r[2] for r in runs.values())
    return ok, total, held


def main(out_dir):
    runs = collections.defaultdict(lambda: collections.defaultdict(lambda: [0, 0, 0]))
    mismatches = 0
    plans = part_plans(out_dir)
    for run, shipped, candidates in plans:
        lists = {"shipped": shipped}
        for name, key in RANKINGS.items():
            lists[name] = chosen(shipped, candidates, key)
        if [g["ok"] for g in lists["shipped order"]] != [g["ok"] for g in shipped]:
            mismatches += 1
        for name, grasps in lists.items():
            r = runs[name][run]
            r[0] += len(grasps) >= MAX_GRASPS
            r[1] += sum(g["ok"] for g in grasps)
            r[2] += len(grasps)
    names = ["shipped"] + list(RANKINGS)
    print(f"{'scene':>5} {'plan':>4}  " + "  ".join(f"{n:>22}" for n in names))
    for run in sorted(runs["shipped"], key=lambda r: (r[1], r[0])):
        cells = []
        for n in names:
            parts, ok, total = runs[n][run]
            cells.append(f"{parts:3d} {ok:4d}/{total:<4d} {100 * ok / max(total, 1):5.1f} %")
        print(f"{run[0]:5d} {run[1]:4d}  " + "  ".join(f"{c:>22}" for c in cells))
    n_parts = len(plans) // max(len(runs["shipped"]), 1)
    for n in names:
        ok, total, held = tally(runs[n], n_parts)
        print(f"{n:>14}: {ok} / {total} passing ({100 * ok / max(total, 1):.2f} %), "
              f"target on {held} of {len(runs[n])} runs")
    print(f"part plans whose merged pool differs from the shipped plan: {mismatches} of {len(plans)}")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
