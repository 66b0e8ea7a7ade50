#!/usr/bin/env bash
# Builds the threaded tests (haptic hand-over, read-ahead reader) under ThreadSanitizer (tests/tsan/) in the clang build dir of
# the fuzzers and runs them; any data race reported fails. Usage: scripts/tsan.sh [build dir].
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(realpath -m "${1:-$root/build-fuzz}")
mkdir -p "$build"
if [ ! -f "$build/build.ninja" ]; then
  CC=clang CXX=clang++ cmake -G Ninja -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DTESSERA_FUZZ=ON -DTESSERA_TESTS=OFF -DTESSERA_BENCH=OFF > "$build/cmake-tsan.log" 2>&1 || { cat "$build/cmake-tsan.log"; exit 1; }
fi
ninja -C "$build" -j"$(nproc)" tsan_haptics
# halt_on_error: the first race ends the run with a non-zero status.
TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1" "$build/tests/tsan/tsan_haptics"
