#!/usr/bin/python3
"""Issue 19, item 5: on how many seeds does a model identified from a record of the simulated motor
reproduce the study's control result as a test bed? For each excitation and model kind, seeds
1-10: `airmotor acquire` a record of sim:low, `airmotor train` (its defaults: hold-out 0.2) on the
first half, `airmotor validate` (test free-run fit), then `airmotor control` on the model with
the PI and limit given, without anti-windup and with clamping. A seed holds when both runs reach
the setpoint (|steady-state error| < 5 % of it), the overshoot without anti-windup is at least
20 %, at least halved with it, and the test free-run fit is at least 70 % (issue 19's criteria,
for the one model). The same PI on the plant itself (sim:low) is printed first.

    /usr/bin/python3 tests/bench/test_bed_seeds.py [--cli build/release/app/airmotor]
        [--kp -1 --ki -4 --limit 38% --setpoint 200] [--seeds 10]

About 30 s per configuration. Prints one JSON line per configuration, then a Markdown table.
"""
import argparse
import json
import os
import shlex
import subprocess
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LEVELS = ["--min", "-850", "--max", "-650"]
# (label, acquire's signal options, record seconds, model)
CONFIGS = [
    ("PRBS, bit 0.275 s, 110 s (the study's)", ["--signal", "prbs", "--clock", "5"], 110, "anfis"),
    ("PRBS, bit 0.275 s, 110 s (the study's)", ["--signal", "prbs", "--clock", "5"], 110, "mlp"),
    ("5-level PRBS, 0.275 s, 110 s", ["--signal", "mlprbs", "--levels", "5", "--clock", "5"], 110,
     "anfis"),
    ("5-level PRBS, 1.98 s, 220 s", ["--signal", "mlprbs", "--levels", "5", "--clock", "36"], 220,
     "anfis"),
    ("5-level PRBS, 1.98 s, 220 s", ["--signal", "mlprbs", "--levels", "5", "--clock", "36"], 220,
     "mlp"),
    ("7-level PRBS, 1.98 s, 220 s", ["--signal", "mlprbs", "--levels", "7", "--clock", "36"], 220,
     "anfis"),
    ("APRBS, hold 0.275-1.1 s, 110 s", ["--signal", "aprbs", "--hold-min", "0.275", "--hold-max",
                                        "1.1"], 110, "anfis"),
]


def run(cli, args):
    out = subprocess.run([cli] + args, capture_output=True, text=True)
    if out.returncode != 0:
        raise RuntimeError(" ".join(args) + ": " + out.stderr.strip())
    return json.loads(out.stdout)


def pi(cli, plant, a, mode, seed, out):
    return run(cli, ["control", "--plant", plant, "--kp", a.kp, "--ki", a.ki, "--setpoint", a.setpoint,
                     "--limit", a.limit, "--duration", "20", "--anti-windup", mode, "--seed", str(seed),
                     "--json", "--out", out])


def holds(none, clamp, fit, setpoint):
    reached = all(abs(r["steady_state_error"]) < 0.05 * setpoint for r in (none, clamp))
    return (reached and none["overshoot_percent"] >= 20 and
            clamp["overshoot_percent"] <= 0.5 * none["overshoot_percent"] and fit >= 70)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--cli", default=os.path.join(ROOT, "build", "release", "app", "airmotor"))
    p.add_argument("--kp", default="-1")
    p.add_argument("--ki", default="-4")
    p.add_argument("--limit", default="38%")
    p.add_argument("--setpoint", default="200")
    p.add_argument("--seeds", type=int, default=10)
    p.add_argument("--mlp-args", default="", help="more `airmotor train` options for the MLP rows, "
                   "as one string: --mlp-args=\"--restarts 8 --checks holdout\"")
    a = p.parse_args()
    tmp = tempfile.mkdtemp()
    csv = os.path.join(tmp, "run.csv")
    setpoint = float(a.setpoint)
    none, clamp = pi(a.cli, "sim:low", a, "none", 1, csv), pi(a.cli, "sim:low", a, "clamp", 1, csv)
    plant = {"overshoot_none": none["overshoot_percent"], "overshoot_clamp": clamp["overshoot_percent"],
             "u_min": none["u_min"], "u_max": none["u_max"], "holds": holds(none, clamp, 100, setpoint)}
    print(json.dumps({"plant": "sim:low", "kp": a.kp, "ki": a.ki, "limit": a.limit, **plant}))
    rows = []
    for label, signal, seconds, model in CONFIGS:
        per = []
        for seed in range(1, a.seeds + 1):
            data, m = os.path.join(tmp, "d.csv"), os.path.join(tmp, "m.json")
            run(a.cli, ["acquire", "--plant", "sim:low"] + signal + LEVELS +
                ["--ts", "0.055", "--duration", str(seconds), "--seed", str(seed), "--json", "--out", data])
            run(a.cli, ["train", "--model", model, "--data", data, "--split", "0.5", "--seed", str(seed),
                        "--json", "--out", m] + (shlex.split(a.mlp_args) if model == "mlp" else []))
            v = run(a.cli, ["validate", "--model", m, "--data", data, "--split", "0.5", "--json"])
            fit = v["sets"]["test"]["mpo"]["fit_percent"]
            n, c = pi(a.cli, m, a, "none", seed, csv), pi(a.cli, m, a, "clamp", seed, csv)
            per.append({"seed": seed, "fit": fit, "none": n["overshoot_percent"],
                        "clamp": c["overshoot_percent"], "holds": holds(n, c, fit, setpoint)})
        row = {"excitation": label, "model": model, "seeds": per, "holds": sum(s["holds"] for s in per)}
        print(json.dumps(row))
        rows.append(row)
    print()
    print("On the plant (sim:low): overshoot %.1f %% without anti-windup, %.1f %% with (limit %s = %.0f .. %.0f)"
          % (plant["overshoot_none"], plant["overshoot_clamp"], a.limit, plant["u_min"], plant["u_max"]))
    print()
    print("| excitation | model | overshoot none / clamp per seed (%) | test MPO fit min (%) | holds |")
    print("|---|---|---|---|---|")
    for r in rows:
        pairs = ", ".join("%.0f/%.0f" % (s["none"], s["clamp"]) for s in r["seeds"])
        print("| %s | %s | %s | %.1f | %d of %d |" % (r["excitation"], r["model"], pairs,
                                                    min(s["fit"] for s in r["seeds"]), r["holds"],
                                                    len(r["seeds"])))


if __name__ == "__main__":
    main()
