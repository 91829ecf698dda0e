#!/usr/bin/python3
"""What `airmotor search` should rank its candidates on (issue 18): for every candidate of a
`search --model mlp --linear --ny 1..4 --nu 1..4 --hidden 0,5,10` on three measured records, seeds
1-3, fitted with `airmotor train` as one network (`--restarts 1`, the search's fit before it
combined 8 starts), its free-run (MPO) MSE on the
held-out part, over the whole estimation part (`airmotor validate`), and on the test part. Prints
one JSON line per record with the Spearman rank correlation of each score with the test MSE over
all candidates and seeds, then a Markdown table (tests/bench/README.md). About 40 s.

    /usr/bin/python3 tests/bench/search_ranking.py [--cli build/release/app/airmotor]
"""
import argparse
import json
import os
import subprocess
import tempfile

import scipy.stats

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DATA = os.path.join(ROOT, "..", "shared", "data")
TANKS = ["--u", "u_V", "--y", "y_V", "--t", "t_s"]
DRIVES = ["--u", "u", "--y", "z_pulley_speed", "--t", "t_s"]
RECORDS = {
    "cascaded-tanks": ["--data", os.path.join(DATA, "cascaded-tanks/estimation.csv"), "--validation",
                       os.path.join(DATA, "cascaded-tanks/test.csv")] + TANKS,
    "drives PRBS 1": ["--data", os.path.join(DATA, "coupled-electric-drives/prbs_record1.csv"),
                      "--split", "0.8"] + DRIVES,
    "drives PRBS 2": ["--data", os.path.join(DATA, "coupled-electric-drives/prbs_record2.csv"),
                      "--split", "0.8"] + DRIVES,
}


def run(cli, args):
    out = subprocess.run([cli] + args, capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--cli", default=os.path.join(ROOT, "build", "release", "app", "airmotor"))
    a = p.parse_args()
    model = os.path.join(tempfile.mkdtemp(), "m.json")
    rows = []
    for name, data in RECORDS.items():
        held, whole, test = [], [], []
        for seed in (1, 2, 3):
            for ny in range(1, 5):
                for nu in range(1, 5):
                    for hidden in (0, 5, 10):
                        t = run(a.cli, ["train", "--model", "mlp", "--linear", "--ny", str(ny), "--nu",
                                        str(nu), "--hidden", str(hidden), "--seed", str(seed),
                                        "--restarts", "1", "--json", "--out", model] + data)
                        v = run(a.cli, ["validate", "--model", model, "--json"] + data)
                        estimation = v["sets"]["estimation"]["mpo"].get("mse")
                        if t.get("holdout_mpo_mse") is None or estimation is None or t.get("mpo_mse_test") is None:
                            continue
                        held.append(t["holdout_mpo_mse"])
                        whole.append(estimation)
                        test.append(t["mpo_mse_test"])
        row = {"record": name, "fits": len(test),
               "spearman_holdout_vs_test": scipy.stats.spearmanr(held, test)[0],
               "spearman_estimation_vs_test": scipy.stats.spearmanr(whole, test)[0]}
        print(json.dumps(row))
        rows.append(row)
    print()
    print("| record | fits | Spearman: held-out MPO vs test MPO | Spearman: estimation-part MPO vs test MPO |")
    print("|---|---|---|---|")
    for r in rows:
        print("| %s | %d | %.2f | %.2f |" % (r["record"], r["fits"], r["spearman_holdout_vs_test"],
                                            r["spearman_estimation_vs_test"]))


if __name__ == "__main__":
    main()
