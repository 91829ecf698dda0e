#!/usr/bin/env bash
# How often tests/firmware/host.mjs (firmata.js) completes its handshake (docs/hardware.md): N
# runs each against airmotor-rig --firmata-pty with firmata.js's own handshake (it waits for a
# boot announcement the rig's board never makes, then queries), against the rig with the
# queries sent at open (what the test does), and the same two against the emulated Uno with the
# genuine StandardFirmata. Prints one JSON line per case: runs, failures, median seconds.
#   bash tests/firmware/handshakes.sh [N]      (default 20; after scripts/firmware.sh and a build)
set -euo pipefail
cd "$(dirname "$0")/../.."
n=${1:-20}
fw=build/firmware
rig=build/release/app/airmotor-rig
work=$(mktemp -d)
trap 'kill $(jobs -p) 2> /dev/null || true; rm -rf "$work"' EXIT

# One host run on DEVICE with ARGS: "ok MILLISECONDS" or "fail MILLISECONDS".
attempt() {
  local start rc=0
  start=$(date +%s%N)
  timeout 30 node "$fw/host.mjs" "$@" > /dev/null 2>&1 || rc=$?
  echo "$([ $rc -eq 0 ] && echo ok || echo fail) $((($(date +%s%N) - start) / 1000000))"
}
report() {  # report CASE FILE
  /usr/bin/python3 - "$1" "$2" <<'PY'
import json, statistics, sys
rows = [line.split() for line in open(sys.argv[2])]
print(json.dumps({"case": sys.argv[1], "runs": len(rows),
                  "failures": sum(r[0] == "fail" for r in rows),
                  "median_seconds": round(statistics.median(float(r[1]) for r in rows) / 1000, 2)}))
PY
}

for mode in wait-announcement at-once; do
  : > "$work/$mode"
  for _ in $(seq "$n"); do
    "$rig" --firmata-pty > "$work/rig.out" 2>&1 &
    pid=$!
    for _ in $(seq 50); do grep -q /dev/pts "$work/rig.out" && break; sleep 0.1; done
    dev=$(grep -o '/dev/pts/[0-9]*' "$work/rig.out" | head -1)
    if [ "$mode" = wait-announcement ]; then
      attempt "$dev" --wait-announcement >> "$work/$mode"
    else
      attempt "$dev" >> "$work/$mode"
    fi
    kill "$pid"; wait "$pid" 2> /dev/null || true
  done
  report "airmotor-rig, $mode" "$work/$mode"
done

for mode in wait-announcement at-once; do
  : > "$work/uno-$mode"
  for _ in $(seq "$n"); do
    rm -f "$work/uno.dev" "$work/uno.port"
    socat PTY,link="$work/uno.dev",raw,echo=0 \
      EXEC:"node $fw/uno.mjs --hex $fw/StandardFirmata.cpp.hex --port-file $work/uno.port" &
    pid=$!
    for _ in $(seq 100); do [ -e "$work/uno.port" ] && break; sleep 0.1; done
    if [ "$mode" = wait-announcement ]; then
      attempt "$work/uno.dev" --wait-announcement >> "$work/uno-$mode"
    else
      attempt "$work/uno.dev" >> "$work/uno-$mode"
    fi
    kill "$pid"; wait "$pid" 2> /dev/null || true
  done
  report "emulated Uno (genuine StandardFirmata), $mode" "$work/uno-$mode"
done
