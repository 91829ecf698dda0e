#!/usr/bin/python3
"""The validation checks' patience (issues 18 and 21): `airmotor train --model mlp` with the
defaults on the real records of holdout_seeds.py (ny = nu = 3) and on narendra_1k (4-15-1), for
each given patience and seeds 0..N-1, and any further train options given after them.

    /usr/bin/python3 tests/bench/patience_seeds.py [--cli build/release/app/airmotor]
        [--patience 0,1,2,3,5,1e6] [--seeds 10] [-- --lm-strategy trainlm ...]

Prints one line per record and patience: the median, worst and best test free-run RMSE (the
OSA test MSE on narendra_1k), the median epochs and train_seconds. Nothing is written to the
repository.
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
DRIVES = ["--u", "u", "--y", "z_pulley_speed", "--t", "t_s", "--ny", "3", "--nu", "3"]


def drives(name):
    return ["--data", os.path.join(DATA, "coupled-electric-drives", name), "--split", "0.8"] + DRIVES


RECORDS = {
    "cascaded tanks": ["--data", os.path.join(DATA, "cascaded-tanks/estimation.csv"),
                       "--validation", os.path.join(DATA, "cascaded-tanks/test.csv"),
                       "--u", "u_V", "--y", "y_V", "--t", "t_s", "--ny", "3", "--nu", "3"],
    "drives PRBS 1": drives("prbs_record1.csv"),
    "drives PRBS 2": drives("prbs_record2.csv"),
    "drives PRBS 3": drives("prbs_record3.csv"),
    "narendra_1k": ["--data", os.path.join(ROOT, "..", "shared", "bench", "data", "narendra_1k.csv"),
                    "--ny", "2", "--nu", "2", "--hidden", "15"],
}


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--cli", default=os.path.join(ROOT, "build", "release", "app", "airmotor"))
    parser.add_argument("--patience", default="0,1,2,3,5,1e6")
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("extra", nargs="*")
    a = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "m.json")
        for name, args in RECORDS.items():
            for patience in a.patience.split(","):
                scores, epochs, seconds = [], [], []
                for seed in range(a.seeds):
                    done = subprocess.run(
                        [a.cli, "train", "--model", "mlp", "--seed", str(seed), "--patience",
                         patience, "--restarts", "1", "--out", out, "--json"] + args + a.extra,
                        capture_output=True, text=True, check=True)
                    j = json.loads(done.stdout)
                    scores.append(j["osa_mse_test"] if name == "narendra_1k"
                                  else math.sqrt(j["mpo_mse_test"]))
                    epochs.append(j["epochs"])
                    seconds.append(j["train_seconds"])
                print(f"{name}, patience {patience}: median {statistics.median(scores):.4g} "
                      f"worst {max(scores):.4g} best {min(scores):.4g}, epochs "
                      f"{statistics.median(epochs):g}, {statistics.median(seconds):.3f} s",
                      flush=True)


if __name__ == "__main__":
    main()
