#!/usr/bin/python3
"""How often five seeds meet issue 18's spread target on the cascaded tanks (the worst seed's
test free-run RMSE at most 1.5x the best's), over twenty seeds rather than one set of five.

    /usr/bin/python3 tests/bench/spread_seeds.py [--cli build/release/app/airmotor] [--seeds 20]

`airmotor train --model mlp --ny N --nu N` (N = 3, 4) on ../shared/data/cascaded-tanks
(estimation -> test) from seeds 1, 501, 1001, ... (1 + 500 i: both sets of holdout_seeds.py,
whose first set is the even i and second the odd i), for the defaults and a few options. For
each it prints the test MPO RMSE per seed, their median and coefficient of variation, and,
over every one of the C(20, 5) = 15504 sets of five of the seeds, the share whose worst over
best exceeds 1.5: the chance that a set of five seeds fails the target. One JSON line per case,
then a Markdown table (tests/bench/README.md). Nothing is written to the repository.
"""
import argparse
import itertools
import json
import math
import os
import statistics
import subprocess
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TANKS = os.path.join(ROOT, "..", "shared", "data", "cascaded-tanks")
CASES = [
    ("defaults (16 starts, checks on the estimation part)", []),
    ("8 starts, checks on the hold-out (the defaults before)",
     ["--restarts", "8", "--checks", "holdout"]),
    ("16 starts, checks on the hold-out", ["--restarts", "16", "--checks", "holdout"]),
    ("8 starts, checks on the estimation part", ["--restarts", "8"]),
    ("--linear (16 bypass starts, checks on the estimation part)", ["--linear"]),
    ("--linear --restarts 8 --checks holdout (the bypass before)",
     ["--linear", "--restarts", "8", "--checks", "holdout"]),
]


def test_rmse(cli, lags, seed, extra, out):
    args = [cli, "train", "--model", "mlp", "--ny", lags, "--nu", lags,
            "--data", os.path.join(TANKS, "estimation.csv"),
            "--validation", os.path.join(TANKS, "test.csv"),
            "--u", "u_V", "--y", "y_V", "--t", "t_s",
            "--seed", str(seed), "--json", "--out", out] + extra
    run = subprocess.run(args, capture_output=True, text=True)
    if run.returncode != 0:
        return float("inf")
    mse = json.loads(run.stdout).get("mpo_mse_test")
    return math.sqrt(mse) if isinstance(mse, (int, float)) and mse >= 0 else float("inf")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--cli", default=os.path.join(ROOT, "build", "release", "app", "airmotor"))
    p.add_argument("--seeds", type=int, default=20)
    a = p.parse_args()
    out = os.path.join(tempfile.mkdtemp(), "m.json")
    seeds = [1 + 500 * i for i in range(a.seeds)]
    rows = []
    for label, extra in CASES:
        for lags in ("3", "4"):
            values = [test_rmse(a.cli, lags, s, extra, out) for s in seeds]
            fives = list(itertools.combinations(values, 5))
            failing = sum(1 for f in fives if max(f) > 1.5 * min(f))
            mean = statistics.mean(values)
            row = {"case": label, "lags": int(lags), "seeds": seeds, "test_mpo_rmse": values,
                   "median": statistics.median(values),
                   "cv": statistics.stdev(values) / mean if math.isfinite(mean) else None,
                   "worst_over_best": max(values) / min(values),
                   "set1_worst_over_best": max(values[0:10:2]) / min(values[0:10:2]),
                   "set2_worst_over_best": max(values[1:10:2]) / min(values[1:10:2]),
                   "share_of_fives_over_1_5": failing / len(fives)}
            rows.append(row)
            print(json.dumps(row), flush=True)
    print()
    print("| case | ny = nu | median (V) | CV | worst / best of %d | set 1, set 2 | sets of five over 1.5x |"
          % a.seeds)
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        print("| %s | %d | %.3g | %.3f | %.2f | %.2f, %.2f | %.0f %% |" % (
            r["case"], r["lags"], r["median"], r["cv"] if r["cv"] is not None else float("nan"), r["worst_over_best"],
            r["set1_worst_over_best"], r["set2_worst_over_best"],
            100 * r["share_of_fives_over_1_5"]))


if __name__ == "__main__":
    main()
