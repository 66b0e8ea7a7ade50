#!/usr/bin/env bash
# README command (2): install, build and run the whole test suite (unit, render, e2e).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
# A short smoke run of every libFuzzer target (clang, ASan+UBSan; docs/reliability.md), reproducible:
# TESSERA_FUZZ_RUNS inputs per target from a fixed seed (default 2000), 0 skips it.
runs=${TESSERA_FUZZ_RUNS:-2000}
if [ "$runs" != 0 ]; then
  FUZZ_RUNS=$runs bash scripts/fuzz.sh 0 build-fuzz
  # The same clang build dir runs the threaded hand-over tests under ThreadSanitizer.
  bash scripts/tsan.sh build-fuzz
fi
