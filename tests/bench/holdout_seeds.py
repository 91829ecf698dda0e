#!/usr/bin/python3
"""Issue 18's targets, measured side by side with `airmotor train` and `airmotor search` on real
records: the test free-run (MPO) RMSE over seeds of the defaults and of the options issue 18 added,
and each record's search (the mean of the 5 best candidates, the default, and the best alone,
`--combine 1`; --linear allowed; ranked on the estimation part's free run, the default, and on the
held-out part's alone) against the ARX search of the same lags.

    /usr/bin/python3 tests/bench/holdout_seeds.py [--cli build/release/app/airmotor] [--seeds 5]
        [--first-seed 1] [--only LABEL-PART]

Prints one JSON line per case, then a Markdown table (tests/bench/README.md). The records are read
in place from ../shared/data; nothing is written to the repository.
"""
import argparse
import json
import math
import os
import statistics
import subprocess
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DATA = os.path.join(ROOT, "..", "shared", "data")

TANKS = ["--u", "u_V", "--y", "y_V", "--t", "t_s"]
DRIVES = ["--u", "u", "--y", "z_pulley_speed", "--t", "t_s"]


def drives(name):
    return os.path.join(DATA, "coupled-electric-drives", name)


# name: (data options, every case or only the short list). The coupled drives follow the
# nonlinear_benchmarks split of each PRBS record (first 400 samples estimation, last 100 test);
# "record 1 -> 2" tests a model of the +-1.0 record on the +-1.5 one, outside its training
# amplitudes (the coverage issue 19 is about), and is kept to show what that does.
RECORDS = {
    "cascaded-tanks": (["--data", os.path.join(DATA, "cascaded-tanks/estimation.csv"),
                        "--validation", os.path.join(DATA, "cascaded-tanks/test.csv")] + TANKS, True),
    "drives PRBS 1 (+-1.0)": (["--data", drives("prbs_record1.csv"), "--split", "0.8"] + DRIVES, True),
    "drives PRBS 2 (+-1.5)": (["--data", drives("prbs_record2.csv"), "--split", "0.8"] + DRIVES, False),
    "drives PRBS 3 (+-0.5)": (["--data", drives("prbs_record3.csv"), "--split", "0.8"] + DRIVES, False),
    "drives record 1 -> 2 (extrapolation)": (["--data", drives("prbs_record1.csv"), "--validation",
                                              drives("prbs_record2.csv")] + DRIVES, False),
    "drives uniform 1 (low)": (["--data", drives("unif_record1_low_amplitude.csv"), "--split", "0.8",
                                "--u", "u11", "--y", "z11_pulley_speed", "--t", "t_s"], False),
    "drives uniform 2 (high)": (["--data", drives("unif_record2_high_amplitude.csv"), "--split", "0.8",
                                 "--u", "u12", "--y", "z12_pulley_speed", "--t", "t_s"], False),
    # Not measured: the workbench's own simulated air motor (sim:low), an APRBS of 300 s over
    # 0..1000 counts, made by airmotor itself (SIM is replaced by the file in main()).
    "air motor sim:low, APRBS 300 s (ny=nu=2)": (["--data", "SIM", "--split", "0.6"], False),
}
SEARCH = "search mlp ny,nu 1..4 hidden 5,10 (defaults: the mean of the 5 best)"
SEARCH_ONE = "search mlp ny,nu 1..4 hidden 5,10, --combine 1 (the best alone: the defaults before)"
LINEAR_SEARCH = "search mlp --linear ny,nu 1..4 hidden 5,10"
LINEAR_ONE = LINEAR_SEARCH + ", --combine 1"
HOLDOUT = LINEAR_SEARCH + ", --score holdout"
ONE = "mlp ny=nu=3, one network (--restarts 1)"
DEFAULTS = "mlp ny=nu=3, defaults (16 starts combined)"
BEFORE = "mlp ny=nu=3, 8 starts checked on the hold-out (the defaults before)"
LINEAR = "mlp ny=nu=3, --linear (16 bypass starts combined)"
SHORT = {ONE, DEFAULTS, BEFORE, LINEAR, "arx ny=nu=3", "search arx ny,nu 1..4", SEARCH, SEARCH_ONE,
         LINEAR_SEARCH, LINEAR_ONE}


def run(cli, args):
    out = subprocess.run([cli] + args, capture_output=True, text=True)
    if out.returncode != 0:
        return {"error": out.stderr.strip()}
    return json.loads(out.stdout)


def rmse(j):
    v = j.get("mpo_mse_test")
    return math.sqrt(v) if isinstance(v, (int, float)) and v >= 0 else float("inf")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--cli", default=os.path.join(ROOT, "build", "release", "app", "airmotor"))
    p.add_argument("--seeds", type=int, default=5)
    p.add_argument("--first-seed", type=int, default=1,
                   help="seeds first, first + 1000, ... (another disjoint set of starts)")
    p.add_argument("--only", default="", help="run only the cases whose label contains this "
                   "(the ARX search is always run: the summary compares with it)")
    a = p.parse_args()
    tmp = tempfile.mkdtemp()
    sim = os.path.join(tmp, "sim.csv")
    subprocess.run([a.cli, "excite", "--signal", "aprbs", "--samples", "6000", "--ts", "0.05", "--min",
                    "0", "--max", "1000", "--hold-min", "0.5", "--hold-max", "3", "--seed", "7", "--out",
                    os.path.join(tmp, "u.csv")], check=True, capture_output=True)
    subprocess.run([a.cli, "acquire", "--plant", "sim", "--input", os.path.join(tmp, "u.csv"), "--ts",
                    "0.05", "--duration", "300", "--out", sim], check=True, capture_output=True)
    rows = []
    summary = []
    for name, (data, every) in RECORDS.items():
        out = os.path.join(tmp, "m.json")
        data = [sim if d == "SIM" else d for d in data]
        lags = "2" if "SIM" in RECORDS[name][0] else None
        mlp3 = ["train", "--model", "mlp", "--ny", "3", "--nu", "3"]
        mlp4 = ["train", "--model", "mlp", "--ny", "4", "--nu", "4"]
        cases = [
            ("mlp ny=nu=3, one network, --holdout 0 (before issue 18)",
             mlp3 + ["--restarts", "1", "--holdout", "0"]),
            (ONE, mlp3 + ["--restarts", "1"]),
            ("mlp ny=nu=4, one network (--restarts 1)", mlp4 + ["--restarts", "1"]),
            (DEFAULTS, mlp3),
            ("mlp ny=nu=4, defaults", mlp4),
            (BEFORE, mlp3 + ["--restarts", "8", "--checks", "holdout"]),
            ("mlp ny=nu=4, 8 starts checked on the hold-out (the defaults before)",
             mlp4 + ["--restarts", "8", "--checks", "holdout"]),
            ("mlp ny=nu=3, --restarts 16 --no-ensemble (the best start)",
             mlp3 + ["--no-ensemble"]),
            (LINEAR, mlp3 + ["--linear"]),
            ("mlp ny=nu=4, --linear", mlp4 + ["--linear"]),
            ("mlp ny=nu=3, --algorithm br --restarts 1", mlp3 + ["--algorithm", "br", "--restarts", "1"]),
            ("arx ny=nu=3", ["train", "--model", "arx", "--ny", "3", "--nu", "3"]),
            ("search arx ny,nu 1..4", ["search", "--model", "arx", "--ny", "1..4", "--nu", "1..4"]),
            (SEARCH, ["search", "--model", "mlp", "--ny", "1..4", "--nu", "1..4", "--hidden", "5,10"]),
            (SEARCH_ONE, ["search", "--model", "mlp", "--ny", "1..4", "--nu", "1..4", "--hidden", "5,10",
                          "--combine", "1"]),
            (LINEAR_SEARCH, ["search", "--model", "mlp", "--linear", "--ny", "1..4", "--nu", "1..4",
                             "--hidden", "5,10"]),
            (LINEAR_ONE, ["search", "--model", "mlp", "--linear", "--ny", "1..4", "--nu", "1..4",
                          "--hidden", "5,10", "--combine", "1"]),
            (HOLDOUT, ["search", "--model", "mlp", "--linear", "--ny", "1..4", "--nu", "1..4",
                       "--hidden", "5,10", "--score", "holdout"]),
        ]
        by_label = {}
        for label, args in cases:
            if not every and label not in SHORT:
                continue
            if a.only and a.only not in label and label != "search arx ny,nu 1..4":
                continue
            # Seeds 1, 1001, 2001, ...: `--restarts R` starts from seeds s .. s + R - 1, so
            # consecutive seeds would share all but one start and their spread would be no spread.
            if lags and args[0] == "train":  # the air motor: ny = nu = 2, the study's lags
                args = [lags if i > 0 and args[i - 1] in ("--ny", "--nu") else x
                        for i, x in enumerate(args)]
                label = label.replace("ny=nu=3", "ny=nu=" + lags)
            seeds = [1] if args[2] == "arx" else [a.first_seed + 1000 * i for i in range(a.seeds)]
            values, seconds = [], []
            for s in seeds:
                j = run(a.cli, args + data + ["--seed", str(s), "--json", "--out", out])
                values.append(rmse(j))
                seconds.append(j.get("train_seconds", j.get("search_seconds", float("nan"))))
            finite = [v for v in values if math.isfinite(v)]
            row = {"record": name, "case": label, "seeds": seeds,
                   "test_mpo_rmse": values,
                   "median": statistics.median(values),
                   "best": min(values), "worst": max(values),
                   "worst_over_best": max(values) / min(values) if finite and min(values) > 0 else None,
                   "seconds_median": statistics.median(seconds)}
            print(json.dumps(row))
            rows.append(row)
            by_label[label] = values
        arx = by_label["search arx ny,nu 1..4"][0]
        for label, score in ((SEARCH, "defaults (the mean of the 5 best)"),
                             (SEARCH_ONE, "--combine 1 (the best alone)"),
                             (LINEAR_SEARCH, "--linear"), (LINEAR_ONE, "--linear --combine 1"),
                             (HOLDOUT, "--linear --score holdout")):
            if label not in by_label:
                continue
            summary.append((name, score, max(by_label[label]) / arx,
                            sum(v < arx for v in by_label[label]), len(by_label[label])))
    print()
    print("| record | case | test MPO RMSE per seed | median | worst / best | s (median) |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        per = ", ".join("%.3g" % v for v in r["test_mpo_rmse"])
        ratio = "%.2f" % r["worst_over_best"] if r["worst_over_best"] is not None else "-"
        if r["worst_over_best"] is not None and r["worst_over_best"] > 1e3:
            ratio = "%.1e" % r["worst_over_best"]
        print("| %s | %s | %s | %.3g | %s | %.2f |" % (r["record"], r["case"], per, r["median"], ratio,
                                                    r["seconds_median"]))
    print()
    print("| record | search mlp | worst seed / search arx | seeds better than search arx |")
    print("|---|---|---|---|")
    for name, score, worst, better, n in summary:
        print("| %s | %s | %.3g | %d of %d |" % (name, score, worst, better, n))


if __name__ == "__main__":
    main()
