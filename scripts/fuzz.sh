#!/usr/bin/env bash
# Builds the libFuzzer targets of the FE deck parsers with clang under ASan+UBSan and runs each for
# a fixed time. Usage: scripts/fuzz.sh [seconds per target, default 60] [build dir, default build-fuzz]
# New crashing inputs are written as crash-* into the build dir; minimise one and add it to
# tests/fuzz/corpus/<format>/ so test_fe_io replays it.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
secs=${1:-60}
build=${2:-$root/build-fuzz}
mkdir -p "$build"
CC=clang CXX=clang++ cmake -G Ninja -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DTESSERA_FUZZ=ON -DTESSERA_TESTS=OFF -DTESSERA_BENCH=OFF > "$build/cmake-fuzz.log" 2>&1 || { cat "$build/cmake-fuzz.log"; exit 1; }
ninja -C "$build" -j"${FUZZ_JOBS:-2}" fuzz_nastran fuzz_lsdyna fuzz_abaqus
status=0
for fmt in nastran lsdyna abaqus; do
  work="$build/fuzz-work/$fmt"
  mkdir -p "$work"
  echo "== fuzz_$fmt for ${secs}s"
  (cd "$build" && "$build/tests/fuzz/fuzz_$fmt" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
      -print_final_stats=1 "$work" "$root/tests/fuzz/corpus/$fmt") || status=1
done
exit $status
