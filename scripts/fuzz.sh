#!/usr/bin/env bash
# Runs the readers' fuzzer (tests/fuzz/fuzz_readers.cpp) under AddressSanitizer and UBSan for
# a while, one process per reader so that a crash in one leaves the others running, and prints
# each reader's JSON line and a total. A crash or hang leaves its reproducer in KEEP
# (current-READER.* or hang-READER.*); run it through the CLI and add it to ../shared/repro.
#   scripts/fuzz.sh [--minutes 60] [--seed 1] [--keep build/asan/fuzz]
set -euo pipefail
cd "$(dirname "$0")/.."
minutes=60
seed=1
keep=build/asan/fuzz
while [ $# -gt 0 ]; do
  case $1 in
    --minutes) minutes=${2:?}; shift 2 ;;
    --seed) seed=${2:?}; shift 2 ;;
    --keep) keep=${2:?}; shift 2 ;;
    *) echo "fuzz.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
bash scripts/setup.sh --preset asan --no-build
[ -f build/asan/CMakeCache.txt ] || cmake --preset asan
cmake --build --preset asan --target airmotor-fuzz -j "$(nproc)"
mkdir -p "$keep"
readers=(csv mat model fis rig preset project)
seconds=$(( minutes * 60 / ${#readers[@]} ))
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:max_allocation_size_mb=100:allocator_may_return_null=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
failed=0
total=0
for reader in "${readers[@]}"; do
  set +e
  line=$(build/asan/tests/fuzz/airmotor-fuzz --target "$reader" --seconds "$seconds" \
           --seed "$seed" --keep "$keep" 2> "$keep/$reader.stderr")
  rc=$?
  set -e
  if [ $rc -eq 0 ] || { [ $rc -eq 1 ] && [ -n "$line" ]; }; then
    # Exit 1 with its line: the cases ran, some refusals were unclear (counted in the line).
    echo "$line"
    total=$(( total + $(echo "$line" | sed 's/.*"executions": \([0-9]*\).*/\1/') ))
    [ $rc -eq 0 ] || failed=1
  else
    failed=1
    echo "{\"target\": \"$reader\", \"exit\": $rc, \"stderr\": \"$keep/$reader.stderr\"}"
  fi
done
echo "fuzz.sh: $total executions in $minutes min; $([ $failed -eq 0 ] && echo 'no crash, hang or unclear refusal' || echo "FAILED: see $keep")"
exit $failed
