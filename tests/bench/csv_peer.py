#!/usr/bin/python3
"""Peer timings for bench_csv: reads the same CSV file with numpy.loadtxt and, when it is
installed, pandas.read_csv, and prints one JSON line per peer like bench_csv's csv_read.

Usage:
    build/.../tests/bench/bench_csv /tmp/bench.csv      # writes and keeps the file
    /usr/bin/python3 tests/bench/csv_peer.py /tmp/bench.csv [RUNS]

Both peers get the numeric columns as float64; the '# key=value' lines and the header row are
skipped. Each is timed best and median of RUNS runs (default 3), like bench_csv.
"""

import json
import os
import statistics
import sys
import time


def head_lines(path):
    """Number of leading '#' lines (metadata) plus the header row."""
    n = 0
    with open(path, "r", encoding="utf-8") as f:
        for line in f:
            n += 1
            if not line.startswith("#"):
                return n
    return n


def bench(name, version, read, path, runs):
    seconds = []
    rows = 0
    for _ in range(runs):
        start = time.perf_counter()
        rows = read()
        seconds.append(time.perf_counter() - start)
    best = min(seconds)
    size = os.path.getsize(path)
    print(json.dumps({
        "bench": name,
        "version": version,
        "rows": rows,
        "bytes": size,
        "runs": runs,
        "seconds_best": round(best, 6),
        "seconds_median": round(statistics.median(seconds), 6),
        "rows_per_second": round(rows / best),
        "mb_per_second": round(size / 1e6 / best, 1),
    }), flush=True)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    path = sys.argv[1]
    runs = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    skip = head_lines(path)

    try:
        import numpy
    except ImportError:
        print(json.dumps({"bench": "csv_read_numpy_loadtxt", "skipped": "numpy not installed"}))
    else:
        bench("csv_read_numpy_loadtxt", numpy.__version__,
              lambda: numpy.loadtxt(path, delimiter=",", skiprows=skip, dtype=float).shape[0],
              path, runs)

    try:
        import pandas
    except ImportError:
        print(json.dumps({"bench": "csv_read_pandas", "skipped": "pandas not installed"}))
    else:
        bench("csv_read_pandas", pandas.__version__,
              lambda: len(pandas.read_csv(path, skiprows=skip - 1, engine="c",
                                          float_precision="round_trip")),
              path, runs)


if __name__ == "__main__":
    main()
