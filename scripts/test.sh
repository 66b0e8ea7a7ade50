#!/usr/bin/env bash
# README command (2): install, build and run the whole test suite (unit, render, e2e).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
# A short smoke run of every libFuzzer target (clang, ASan+UBSan; docs/reliability.md):
# TESSERA_FUZZ_SECONDS per target (default 5), 0 skips it.
secs=${TESSERA_FUZZ_SECONDS:-5}
if [ "$secs" != 0 ]; then
  bash scripts/fuzz.sh "$secs" build-fuzz
fi
