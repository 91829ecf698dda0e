#!/usr/bin/python3
"""A model as a control test bed beyond the inputs it was identified on, over seeds: `airmotor
train` on an APRBS record of the simulated motor over -900..-650 counts, then `airmotor control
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
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CASES = [("defaults (8 starts combined)", []), ("--linear (8 bypass starts combined)", ["--linear"]),
         ("one network (--restarts 1)", ["--restarts", "1"]),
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
        print("| case | closed-loop fit %% per seed (1-%d) | median | worst |" % a.seeds)
        print("|---|---|---|---|")
        for label, extra in CASES:
            fits = []
            for seed in range(1, a.seeds + 1):
                subprocess.run([a.cli, "train", "--data", record, "--model", "mlp", "--ny", "2", "--nu",
                                "2", "--hidden", "10", "--seed", str(seed), "--out", model] + extra,
                               check=True, capture_output=True)
                out = subprocess.run([a.cli, "control", "--plant", model, "--compare", "sim:low", "--kp",
                                      "-1", "--ki", "-1", "--setpoint", "190", "--limit", "-900:0",
                                      "--anti-windup", "clamp", "--duration", "10", "--json", "--out",
                                      os.path.join(tmp, "pi.csv")], check=True, capture_output=True,
                                     text=True)
                fits.append(json.loads(out.stdout)["closed_loop_fit_percent"])
            print("| %s | %s | %.1f | %.1f |" % (label, ", ".join("%.1f" % f for f in fits),
                                                 statistics.median(fits), min(fits)))


if __name__ == "__main__":
    main()
