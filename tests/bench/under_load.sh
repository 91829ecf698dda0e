#!/usr/bin/env bash
# `airmotor train` on narendra_1k (4-15-1, 500 epochs, --holdout 0, one network: --restarts 1),
# seeds 0-4 twice, with both cores kept busy by two shell loops, beside scipy's MINPACK LM
# under the same load (../shared/bench/peer_scipy.py, seeds 0-2): issue 21's "fast under load".
#   tests/bench/under_load.sh [AIRMOTOR] [OTHER_AIRMOTOR]   (0 as the third argument: no load)
set -euo pipefail
cd "$(dirname "$0")/../.."
data=../shared/bench/data/narendra_1k.csv
ours=${1:-build/release/app/airmotor}
other=${2:-}
load=${3:-1}
pids=()
if [ "$load" = 1 ]; then
  for _ in 1 2; do (while :; do :; done) & pids+=($!); done
  trap 'kill "${pids[@]}"' EXIT
  sleep 1
fi
out=$(mktemp -d)
for round in 1 2; do
  for seed in 0 1 2 3 4; do
    for bin in "$ours" $other; do
      "$bin" train --data "$data" --model mlp --ny 2 --nu 2 --nk 1 --hidden 15 --epochs 500 \
        --seed "$seed" --holdout 0 --restarts 1 --out "$out/m.json" --json |
        /usr/bin/python3 -c "import json,sys; print(json.dumps({'bin': sys.argv[1], 'seed': int(sys.argv[2]), 'train_seconds': json.load(sys.stdin)['train_seconds']}))" "$bin" "$seed"
    done
  done
done
for seed in 0 1 2; do
  OMP_NUM_THREADS=1 /usr/bin/python3 ../shared/bench/peer_scipy.py "$data" --seed "$seed" | tail -1
done
rm -rf "$out"
