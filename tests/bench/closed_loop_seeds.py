#!/usr/bin/python3
"""A model as a control test bed beyond the inputs it was identified on, over seeds 1, 1001, ...:
`airmotor train` on an APRBS record of the simulated motor over -900..-650 counts, then `airmotor control
--plant MODEL --compare sim:low` with a PI (Kp = Ki = -1, limits -900..0, clamp) at 190 rev/min,
which drives the input out of that range. Prints the closed-loop fit (%) of each case per seed
(tests/bench/README.md, issue 18).

    /usr/bin/python3 tests/bench/closed_loop_seeds.py [--cli build/release/app/airmotor] [--seeds 5]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CASES = [("defaults (16 starts, checks on the estimation part)", []),
         ("8 starts, checks on the hold-out (the defaults before)",
          ["--restarts", "8", "--checks", "holdout"]),
         ("--linear (16 bypass starts)", ["--linear"]),
         ("--linear --restarts 8 --checks holdout (the bypass before)",
          ["--linear", "--restarts", "8", "--checks", "holdout"]),
         ("one network (--restarts 1)", ["--restarts", "1"]),
         ("one network checked on the estimation part (--restarts 1 --checks estimation)",
          ["--restarts", "1", "--checks", "estimation"]),
         ("one bypass network (--linear --restarts 1)", ["--linear", "--restarts", "1"])]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--cli", default=os.path.join(ROOT, "build", "release", "app", "airmotor"))
    p.add_argument("--seeds", type=int, default=5)
    a = p.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        record, model = os.path.join(tmp, "r.csv"), os.path.join(tmp, "m.json")
        subprocess.run([a.cli, "acquire", "--plant", "sim:low", "--signal", "aprbs", "--min", "-900",
                        "--max", "-650", "--ts", "0.055", "--duration", "120", "--seed", "7", "--out",
                        record], check=True, capture_output=True)
        # Seeds 1, 1001, 2001, ...: `--restarts R` starts from seeds s .. s + R - 1, so
        # consecutive seeds would share all but one start.
        seeds = [1 + 1000 * i for i in range(a.seeds)]
        print("| case | closed-loop fit %% per seed (%s) | median | worst |"
              % ", ".join(str(s) for s in seeds))
        print("|---|---|---|---|")
        for label, extra in CASES:
            fits = []
            for seed in seeds:
                subprocess.run([a.cli, "train", "--data", record, "--model", "mlp", "--ny", "2", "--nu",
                                "2", "--hidden", "10", "--seed", str(seed), "--out", model] + extra,
                               check=True, capture_output=True)
                out = subprocess.run([a.cli, "control", "--plant", model, "--compare", "sim:low", "--kp",
                                      "-1", "--ki", "-1", "--setpoint", "190", "--limit", "-900:0",
                                      "--anti-windup", "clamp", "--duration", "10", "--json", "--out",
                                      os.path.join(tmp, "pi.csv")], capture_output=True, text=True)
                # A model whose closed loop the command refuses (a non-finite run) is a failure:
                # it counts as -inf and its message goes to stderr.
                if out.returncode != 0:
                    print("seed %d, %s: %s" % (seed, label, out.stderr.strip()), file=sys.stderr)
                    fits.append(float("-inf"))
                else:
                    fits.append(json.loads(out.stdout)["closed_loop_fit_percent"])
            print("| %s | %s | %.1f | %.1f |" % (label, ", ".join("%.1f" % f for f in fits),
                                                 statistics.median(fits), min(fits)))


if __name__ == "__main__":
    main()
