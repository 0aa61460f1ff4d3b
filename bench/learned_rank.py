#!/usr/bin/env python3
"""Whether a ranking learned from some drops' candidates carries over to other drops.

    python3 bench/learned_rank.py TRAIN_DIR TEST_DIR

Both directories are bench/candidate_pool.sh output. A logistic model of "passes fitgrasp-eval"
is fitted to every candidate of TRAIN_DIR's pools (the terms the plan reports for each grasp, no
gripper names: point-to-plane RMS and its square, coverage, normal error, virtual support, clear
approach, tilted and slid family members, log(1 + seed index); each standardised, L2 0.01,
Newton's method). TEST_DIR's pools are then ranked by it, merged and cut to 10 as
bench/rank_pool.py does, and scored beside the shipped order, the score alone and an oracle, per
(scene seed, plan seed) and in total. This is the question issue [5/7] inherits: the pools hold
passing grasps that ranking by the fit alone does not pick (docs/planner.md, thirty-eighth and
thirty-ninth Measured entries). Standard library only.
"""
import collections
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import rank_pool  # noqa: E402

TERMS = ["rms_mm", "rms_mm^2", "coverage", "normal_error", "virtual_support", "clear_approach",
         "tilted", "slid", "log_seed"]
L2 = 0.01
ITERATIONS = 30


def terms(g):
    rms = g["point_to_plane_rms"] * 1e3
    return [rms, rms * rms, g["coverage"], g["normal_error"], g["virtual_support"],
            float(g["clear_approach"]), float(g.get("family_tilt", 0.0) != 0.0),
            float(g.get("family_slide", 0.0) != 0.0), math.log1p(g["seed_index"])]


def solve(a, b):
    """x with a·x = b (Gaussian elimination with partial pivoting; a is small and well posed)."""
    n = len(b)
    m = [row[:] + [b[i]] for i, row in enumerate(a)]
    for c in range(n):
        p = max(range(c, n), key=lambda r: abs(m[r][c]))
        m[c], m[p] = m[p], m[c]
        for r in range(c + 1, n):
            f = m[r][c] / m[c][c]
            for k in range(c, n + 1):
                m[r][k] -= f * m[c][k]
    x = [0.0] * n
    for r in range(n - 1, -1, -1):
        x[r] = (m[r][n] - sum(m[r][k] * x[k] for k in range(r + 1, n))) / m[r][r]
    return x


def fit(rows, labels):
    """Standardisation and weights (bias last) of an L2-regularised logistic regression."""
    n, d = len(rows), len(rows[0])
    mean = [sum(r[j] for r in rows) / n for j in range(d)]
    sd = [math.sqrt(sum((r[j] - mean[j]) ** 2 for r in rows) / n) + 1e-9 for j in range(d)]
    z = [[(r[j] - mean[j]) / sd[j] for j in range(d)] + [1.0] for r in rows]
    w = [0.0] * (d + 1)
    for _ in range(ITERATIONS):
        grad = [L2 * wj for wj in w]
        hess = [[L2 * (i == j) for j in range(d + 1)] for i in range(d + 1)]
        for zi, yi in zip(z, labels):
            s = sum(a * b for a, b in zip(zi, w))
            p = 1.0 / (1.0 + math.exp(-max(-30.0, min(30.0, s))))
            for j in range(d + 1):
                grad[j] += (p - yi) * zi[j] / n
                q = p * (1.0 - p) * zi[j] / n
                for k in range(j, d + 1):
                    hess[j][k] += q * zi[k]
        for j in range(d + 1):
            for k in range(j):
                hess[j][k] = hess[k][j]
        step = solve(hess, grad)
        w = [wj - sj for wj, sj in zip(w, step)]
    return mean, sd, w


def runs_of(plans, key):
    runs = collections.defaultdict(lambda: [0, 0, 0])
    for run, shipped, candidates in plans:
        grasps = rank_pool.chosen(shipped, candidates, key)
        r = runs[run]
        r[0] += len(grasps) >= rank_pool.MAX_GRASPS
        r[1] += sum(g["ok"] for g in grasps)
        r[2] += len(grasps)
    return runs


def main(train_dir, test_dir):
    train = rank_pool.part_plans(train_dir)
    test = rank_pool.part_plans(test_dir)
    rows = [terms(g) for _, _, candidates in train for g in candidates]
    labels = [1.0 if g["ok"] else 0.0 for _, _, candidates in train for g in candidates]
    mean, sd, w = fit(rows, labels)
    print(f"trained on {len(rows)} candidates of {len(train)} part plans ({train_dir}); "
          "weights per standard deviation:")
    print("  " + "  ".join(f"{t} {wj:+.2f}" for t, wj in zip(TERMS, w)) + f"  bias {w[-1]:+.2f}")

    def learned(g):
        x = terms(g)
        return -sum(wj * (xj - m) / s for wj, xj, m, s in zip(w, x, mean, sd))

    n_parts = len(test) // max(len({run for run, _, _ in test}), 1)
    rankings = {
        "shipped order": lambda g: (not g["clear_approach"], -g["score"]),
        "score alone": lambda g: -g["score"],
        "learned": learned,
        "oracle": lambda g: (not g["ok"], not g["clear_approach"], -g["score"]),
    }
    for name, key in rankings.items():
        runs = runs_of(test, key)
        ok, total, held = rank_pool.tally(runs, n_parts)
        per_run = " ".join(f"s{s}p{p} {r[0]} {100 * r[1] / max(r[2], 1):.1f} %"
                           for (s, p), r in sorted(runs.items()))
        print(f"{name:>14}: {ok} / {total} passing ({100 * ok / max(total, 1):.2f} %), target on "
              f"{held} of {len(runs)} runs  [{per_run}]")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
