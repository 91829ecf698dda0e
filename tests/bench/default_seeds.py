#!/usr/bin/python3
"""Issue 21's first target, side by side: `airmotor train` on narendra_1k (4-15-1, 500 epochs)
with its defaults, and with each of the given variants, against scipy-lm (MINPACK,
../shared/bench/peer_scipy.py) for the same seeds, one seed after the other.

    /usr/bin/python3 tests/bench/default_seeds.py [--cli build/release/app/airmotor] [--seeds 20]
        [--variant "--holdout 0"] [--variant "--patience 0"] ...

Prints one JSON line per run, then a Markdown table: medians of the OSA and MPO test MSE, their
ratio to scipy's, the median train_seconds and scipy's over ours. Nothing is written to the
repository.
"""
import argparse
import json
import os
import shlex
import statistics
import subprocess
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BENCH = os.path.join(ROOT, "..", "shared", "bench")
DATA = os.path.join(BENCH, "data", "narendra_1k.csv")
PROBLEM = ["--data", DATA, "--model", "mlp", "--ny", "2", "--nu", "2", "--nk", "1",
           "--hidden", "15", "--epochs", "500"]


def ours(cli, seed, extra, out):
    args = [cli, "train"] + PROBLEM + ["--seed", str(seed), "--out", out, "--json"] + extra
    done = subprocess.run(args, capture_output=True, text=True, check=True)
    return json.loads(done.stdout)


def scipy(seed):
    env = dict(os.environ, OMP_NUM_THREADS="1")
    done = subprocess.run(["/usr/bin/python3", os.path.join(BENCH, "peer_scipy.py"), DATA,
                           "--seed", str(seed)], capture_output=True, text=True, check=True,
                          env=env)
    return json.loads(done.stdout.strip().splitlines()[-1])


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--cli", default=os.path.join(ROOT, "build", "release", "app", "airmotor"))
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--variant", action="append", default=[])
    a = parser.parse_args()
    cases = [("defaults", [])] + [(v, shlex.split(v)) for v in a.variant]
    runs = {name: [] for name, _ in cases}
    runs["scipy-lm"] = []
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "m.json")
        for seed in range(a.seeds):
            for name, extra in cases:
                j = ours(a.cli, seed, extra, out)
                j["case"], j["seed"] = name, seed
                print(json.dumps(j), flush=True)
                runs[name].append(j)
            j = scipy(seed)
            j["case"] = "scipy-lm"
            print(json.dumps(j), flush=True)
            runs["scipy-lm"].append(j)

    def median(name, key):
        return statistics.median(r[key] for r in runs[name])

    ref = {k: median("scipy-lm", k) for k in ("osa_mse_test", "mpo_mse_test", "train_seconds")}
    print(f"\nnarendra_1k, seeds 0-{a.seeds - 1}, medians (same run)\n")
    print("| case | OSA test MSE | / scipy's | MPO test MSE | / scipy's | epochs | train s "
          "| scipy s / ours |")
    print("|---|---|---|---|---|---|---|---|")
    for name in ["scipy-lm"] + [n for n, _ in cases]:
        osa, mpo, sec = (median(name, k) for k in ("osa_mse_test", "mpo_mse_test",
                                                    "train_seconds"))
        epochs = median(name, "epochs") if name != "scipy-lm" else median(name, "iterations")
        label = f"`airmotor train` {name}" if name != "scipy-lm" else name
        print(f"| {label} | {osa:.3g} | {osa / ref['osa_mse_test']:.2f} | {mpo:.3g} | "
              f"{mpo / ref['mpo_mse_test']:.2f} | {epochs:g} | {sec:.3f} | "
              f"{ref['train_seconds'] / sec:.1f}x |")


if __name__ == "__main__":
    main()
