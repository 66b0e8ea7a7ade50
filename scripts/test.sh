#!/usr/bin/env bash
# README command (2): install, build and run the whole test suite (unit, render, e2e).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
