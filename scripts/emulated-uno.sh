#!/usr/bin/env bash
# The emulated Arduino Uno with the genuine StandardFirmata (docs/hardware.md, issue 26) as a
# serial device a lab can open like a board on USB, until Ctrl-C:
#   bash scripts/emulated-uno.sh [DEVICE]     (default /tmp/airmotor-uno; after scripts/setup.sh)
# then, e.g.:
#   airmotor acquire --backend 'firmata:///tmp/airmotor-uno?baud=57600' \
#     --rig resources/rigs/arduino-uno.json --signal prbs --min 900 --max 1000 --duration 5 --out d.csv
# Its analog inputs sit at 0 V unless set on its control port (127.0.0.1, the port in
# DEVICE.port: one JSON line per request, e.g. {"analog": 0, "volts": 2.5}; {"pins": true} reads
# every pin).
set -euo pipefail
cd "$(dirname "$0")/.."
device=${1:-/tmp/airmotor-uno}
fw=build/firmware
if [ ! -f "$fw/StandardFirmata.cpp.hex" ] || [ ! -d "$fw/node_modules/avr8js" ]; then
  bash scripts/firmware.sh
fi
echo "emulated Uno on $device (control port in $device.port); Ctrl-C stops it" >&2
exec socat "PTY,link=$device,raw,echo=0" \
  "EXEC:node $fw/uno.mjs --hex $fw/StandardFirmata.cpp.hex --port-file $device.port"
