#!/usr/bin/python3
"""How much of the NARX comparison with scipy-lm is the minimiser, and how much the seed.

Runs, on the peer problem of ../shared/bench (4-15-1 tanh, narendra_1k), from the peers' own
starts (narx_common.nguyen_widrow) for seeds 0 .. N-1 and at scipy's budget of 500 evaluations:
  - ours:     bench_narx (trust region, steps refined through J), and with `--plain` also the
              steps on the normal equations alone;
  - scipy-lm: least_squares(method='lm', max_nfev=500) exactly as peer_scipy.py (its Model);
  - control:  scipy-lm again from the same starts times (1 + 1e-15 * N(0,1)), a few ulps: how
              far scipy is from itself when only rounding differs.
and prints one JSON line: medians, seed-by-seed agreement with scipy (within 0.1 %), a Wilcoxon
signed-rank test of log(ours / scipy), and the share of random 5-seed subsets whose median OSA
test MSE is above scipy's (the issue's criterion, "no worse than its median", on 5 seeds), for
ours and for the control. Per-seed lines go to OUT/*.jsonl.

Usage (from the repository root; about 2 minutes for 50 seeds):
  /usr/bin/python3 tests/bench/narx_seeds.py [--seeds 50] [--plain] [--out /tmp/narx_seeds]
      [--bench build/release/tests/bench/bench_narx] [--data ../shared/bench/data/narendra_1k.csv]
The peers' code is imported from ../shared/bench, not copied.
"""
import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np
from scipy.optimize import least_squares
from scipy.stats import wilcoxon

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "..", "shared", "bench"))
import narx_common as nc  # noqa: E402
from peer_scipy import Model  # noqa: E402

KEYS = ("osa_mse_train", "osa_mse_test", "mpo_mse_test")


def scipy_run(prob, p0):
    m = Model(prob.X, prob.t, 0.0)
    m.t0 = time.perf_counter()
    res = least_squares(m.fun, p0, jac=m.jac, method="lm", max_nfev=500)
    seconds = time.perf_counter() - m.t0
    tr, te, mpo = nc.metrics(prob, res.x)
    return {"train_seconds": seconds, "osa_mse_train": tr, "osa_mse_test": te, "mpo_mse_test": mpo}


def ours_runs(bench, data, seeds, starts, plain):
    cmd = [bench, data, str(seeds), "trust-region", "1", starts, "500"] + (["plain"] if plain else [])
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    rows = [json.loads(line) for line in out.splitlines() if '"seed"' in line]
    return sorted(rows, key=lambda r: r["seed"])


def compare(name, runs, reference, rng):
    a = {k: np.array([r[k] for r in runs]) for k in KEYS + ("train_seconds",)}
    b = {k: np.array([r[k] for r in reference]) for k in KEYS + ("train_seconds",)}
    test_ratio = a["osa_mse_test"] / b["osa_mse_test"]
    moved = np.abs(np.log(test_ratio)) > 1e-3
    subsets = [rng.choice(len(runs), 5, replace=False) for _ in range(20000)]
    worse = np.array([np.median(a["osa_mse_test"][s]) / np.median(b["osa_mse_test"][s]) for s in subsets])
    out = {"runs": name, "seeds": len(runs),
           "median_train_seconds": float(np.median(a["train_seconds"]))}
    for k in KEYS:
        out["median_" + k] = float(np.median(a[k]))
        out["median_ratio_" + k] = float(np.median(a[k]) / np.median(b[k]))
        out["same_" + k] = int(np.sum(np.abs(a[k] / b[k] - 1) < 1e-3))
    out["test_lower"] = int(np.sum(test_ratio < 1 - 1e-3))
    out["test_higher"] = int(np.sum(test_ratio > 1 + 1e-3))
    out["mean_log_ratio_test"] = float(np.mean(np.log(test_ratio)))
    out["wilcoxon_p_test"] = float(wilcoxon(np.log(test_ratio[moved])).pvalue) if moved.sum() > 5 else None
    out["subsets5_worse"] = float(np.mean(worse > 1.0 + 1e-9))
    out["subsets5_worse_by_1pc"] = float(np.mean(worse > 1.01))
    out["seeds0_4_ratio_test"] = float(np.median(a["osa_mse_test"][:5]) / np.median(b["osa_mse_test"][:5]))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=50)
    ap.add_argument("--plain", action="store_true", help="also the unrefined steps")
    ap.add_argument("--out", default="/tmp/narx_seeds")
    ap.add_argument("--bench", default=os.path.join(ROOT, "build/release/tests/bench/bench_narx"))
    ap.add_argument("--data", default=os.path.join(ROOT, "..", "shared/bench/data/narendra_1k.csv"))
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    starts = os.path.join(a.out, "starts")
    os.makedirs(starts, exist_ok=True)
    for seed in range(a.seeds):
        np.savetxt(os.path.join(starts, "p0_%d.txt" % seed), nc.nguyen_widrow(seed), fmt="%.17g")

    prob = nc.Problem(a.data)
    runs = {"ours": ours_runs(a.bench, a.data, a.seeds, starts, False)}
    if a.plain:
        runs["ours_plain"] = ours_runs(a.bench, a.data, a.seeds, starts, True)
    scipy_rows, control_rows = [], []
    for seed in range(a.seeds):
        p0 = nc.nguyen_widrow(seed)
        scipy_rows.append(dict(seed=seed, **scipy_run(prob, p0)))
        noise = np.random.default_rng(1000 + seed).standard_normal(p0.size)
        control_rows.append(dict(seed=seed, **scipy_run(prob, p0 * (1 + 1e-15 * noise))))
    runs["scipy_control"] = control_rows
    for name, rows in list(runs.items()) + [("scipy", scipy_rows)]:
        with open(os.path.join(a.out, name + ".jsonl"), "w") as f:
            for r in rows:
                f.write(json.dumps(r) + "\n")
    rng = np.random.default_rng(0)
    summary = [compare(name, rows, scipy_rows, rng) for name, rows in runs.items()]
    print(json.dumps({"bench": "narx_seed_study", "dataset": os.path.basename(a.data),
                      "scipy_median_osa_mse_test": float(np.median([r["osa_mse_test"] for r in scipy_rows])),
                      "scipy_median_train_seconds": float(np.median([r["train_seconds"] for r in scipy_rows])),
                      "against_scipy": summary}))


if __name__ == "__main__":
    main()
