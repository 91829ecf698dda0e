#!/usr/bin/env bash
# Retakes the README's screenshots (docs/images/) at 1366x768, the projector size the workbench
# is made to fit (issue 23), with ../shared/tools/screenshot on a virtual display. Each runs in a
# fresh home (no remembered layout or settings) on a 60 s APRBS record of the simulator.
#   scripts/screenshots.sh [OUT_DIR]      (default docs/images)
# Needs a release build (scripts/setup.sh) and the shared tools beside the repository.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-docs/images}
shot=../shared/tools/screenshot
app=build/release/app/airmotor-workbench
cli=build/release/app/airmotor
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$cli" acquire --plant sim:low --signal aprbs --duration 60 --ts 0.055 --seed 3 \
  --out "$work/rec.csv" > /dev/null
mkdir -p "$out"
take() {  # take NAME WAIT [--script S] -- ARGS...
  local name=$1 wait=$2
  shift 2
  local home
  home=$(mktemp -d -p "$work")
  HOME=$home XDG_CONFIG_HOME=$home/config XDG_DATA_HOME=$home/data \
    "$shot" "$out/$name.png" --wait "$wait" --size 1366x768 "$@" > /dev/null
  echo "$out/$name.png"
}
data=("$work/rec.csv" -u u -y y -t t)
take acquisition 25 -- "$app" --acquire
take training 30 -- "$app" "${data[@]}" --train
take validation 40 -- "$app" "${data[@]}" --train --validate predictions
take correlations 40 -- "$app" "${data[@]}" --train --validate correlations
take horizons 40 -- "$app" "${data[@]}" --train --validate horizons
take anfis 30 -- "$app" "${data[@]}" --train --train-model anfis
take control 40 -- "$app" --control
take gain-preview 25 -- "$app" --tune simc
take presentation 25 -- "$app" --tune simc --presentation
take control-schedule 25 --script scripts/screenshots/control-schedule.sh -- "$app"
take control-relay 25 --script scripts/screenshots/control-relay.sh -- "$app"
