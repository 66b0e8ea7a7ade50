#!/bin/sh
# Relaxation side by side (docs/performance.md "Relaxation: CGAL side by side"): CGAL 5.5's
# tangential_relaxation and angle_and_area_smoothing on every part of each deck (bench_cgal_compare,
# built with -DTESSERA_BENCH_CGAL=ON), and `tessera fe relax` on the same deck measured with
# `tessera fe deviation` against the deck as read, so both columns use the same distance.
#   scripts/compare_relax.sh [BUILD_DIR] [ITERATIONS]   (writes BUILD_DIR/compare_relax/)
set -eu
build=${1:-build}
iterations=${2:-10}
data=$(dirname "$0")/../../shared/data/fe
out=$build/compare_relax
mkdir -p "$out"
for deck in pynastran__W1000BOstat.dat pynastran__wingbox_stitched_together-000.bdf pynastran__ISat_Dploy_Sm.dat pydyna__beer_can_mesh.k; do
  name=${deck%.*}
  echo "== $deck"
  "$build/bench/bench_cgal_compare" "$data/$deck" --iterations "$iterations" --json >"$out/$name.cgal.json"
  "$build/bench/bench_cgal_compare" "$data/$deck" --iterations "$iterations" 2>/dev/null | tee "$out/$name.cgal.txt"
  ext=${deck##*.}
  if "$build/tessera" fe --help 2>&1 | grep -qE "^ +relax( |$)"; then
    "$build/tessera" fe relax "$data/$deck" -o "$out/$name.relaxed.$ext" --json >"$out/$name.relax.json"
    "$build/tessera" fe deviation "$out/$name.relaxed.$ext" --reference "$data/$deck" --json | tee "$out/$name.relax_deviation.json"
    # Minimum angle and angle histogram of the relaxed deck, triangulated as the CGAL rows are ("input").
    "$build/bench/bench_cgal_compare" "$out/$name.relaxed.$ext" --iterations 1 --json >"$out/$name.relaxed.cgal.json" 2>/dev/null
  else
    echo "tessera fe relax: not in this build; the tessera column stays empty"
  fi
done
