#!/usr/bin/env bash
# Builds every libFuzzer target (tests/fuzz/fuzz_*.cpp) with clang under ASan+UBSan and runs each for
# a fixed time from its seeds in tests/fuzz/corpus/<name>/ (fuzz_nastran -> nastran/, fuzz_mesh_off
# -> mesh_off/). Usage: scripts/fuzz.sh [seconds per target, default 60] [build dir, default build-fuzz];
# FUZZ_RUNS=N runs N inputs per target from seed 1 instead (reproducible, as CI does).
# New inputs found go to the build dir (fuzz-work/<name>/), crashes as crash-* there: minimise one
# and add it to the corpus folder so the unit tests replay it (tests/unit/fe_io/corpus_replay_test.cpp).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
secs=${1:-60}
build=$(realpath -m "${2:-$root/build-fuzz}")
mkdir -p "$build"
CC=clang CXX=clang++ cmake -G Ninja -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DTESSERA_FUZZ=ON -DTESSERA_TESTS=OFF -DTESSERA_BENCH=OFF > "$build/cmake-fuzz.log" 2>&1 || { cat "$build/cmake-fuzz.log"; exit 1; }
# Leaks inside a library's own error paths that tessera cannot free are listed, with reasons, in
# tests/fuzz/lsan.supp; every other leak fails the run.
export LSAN_OPTIONS="suppressions=$root/tests/fuzz/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
IFS=";" read -r -a targets < "$build/fuzz_targets.txt" || true  # one line, no newline
ninja -C "$build" -j"${FUZZ_JOBS:-$(nproc)}" "${targets[@]}"
status=0
for t in "${targets[@]}"; do
  name=${t#fuzz_}
  work="$build/fuzz-work/$name"
  mkdir -p "$work"
  seeds="$root/tests/fuzz/corpus/$name"
  [ -d "$seeds" ] || seeds=""
  if [ -n "${FUZZ_RUNS:-}" ]; then
    # Reproducible mode (CI): a fixed number of inputs from a fixed seed, from the kept corpus only.
    rm -rf "$work"; mkdir -p "$work"
    budget=(-runs="$FUZZ_RUNS" -seed=1)
    echo "== $t for $FUZZ_RUNS runs"
  else
    budget=(-max_total_time="$secs")
    echo "== $t for ${secs}s"
  fi
  (cd "$work" && "$build/tests/fuzz/$t" "${budget[@]}" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
      -print_final_stats=1 "$work" $seeds > "$work/log.txt" 2>&1) || { status=1; tail -40 "$work/log.txt"; }
  grep -E "^stat::number_of_executed_units|^stat::new_units_added" "$work/log.txt" | tr '\n' ' '; echo
done
exit $status
