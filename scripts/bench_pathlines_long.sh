#!/usr/bin/env bash
# Long-trajectory pathline figures (docs/performance.md, "Solvent filters and pathlines"; not run in
# CI): a 50,000-frame XTC made by concatenating TEM-1's 200-frame XTC 250 times (XTC frames are
# self-contained, so the bytes of whole files concatenate into a valid XTC; the simulation time
# restarts every 200 frames, which pathlines does not use beyond frames 0 and 1), and a
# 5,000-frame one beside it. Runs tessera mol pathlines plain, under mpirun -n 1 and -n 2, and
# reports wall seconds and max RSS (/usr/bin/time -v, per rank under mpirun), each run twice (the
# 2-core VM is noisy). The outputs of every run must be identical (timing keys aside).
# usage: scripts/bench_pathlines_long.sh [BUILD_DIR] [SHARED_DATA]   (generated files under $TMPDIR, deleted at the end)
set -euo pipefail
build=${1:-build}
data=${2:-../shared/data}
exe=$build/tessera
top=$data/mol/traj/tem1/tem1_water.pqr
src=$data/mol/traj/tem1/tem1_water_40ps.xtc
tmp=${TMPDIR:-/tmp}/tessera_bench_pathlines.$$
roi=${ROI:-sphere 61.060005 61.140003 32.25 8}
extra=${EXTRA:---extend-frames 5 --persist 3}
mkdir -p "$tmp"
trap 'rm -rf "$tmp"' EXIT
[ -x "$exe" ] || { echo "no $exe (build it first)"; exit 1; }
command -v mpirun >/dev/null || { echo "no mpirun (Debian: openmpi-bin)"; exit 1; }

frames=$("$exe" mol pathlines "$top" "$src" --roi "$roi" --json | /usr/bin/python3 -c 'import json,sys; print(json.load(sys.stdin)["frames"])')
need_mb=$(( $(stat -c %s "$src") * 275 / 1000000 ))
avail_mb=$(df -Pm "$tmp" | awk 'NR==2 {print $4}')
echo "# source: $src, $frames frames; need ~${need_mb} MB in $tmp, $avail_mb MB free"
[ "$avail_mb" -gt "$need_mb" ] || { echo "not enough disk in $tmp"; exit 1; }
for copies in 25 250; do
  out=$tmp/tem1_$((copies * frames)).xtc
  for _ in $(seq "$copies"); do cat "$src"; done > "$out"
done
export OMPI_MCA_btl_vader_single_copy_mechanism=none OMPI_MCA_rmaps_base_oversubscribe=1
echo "# machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg), $(date -u +%FT%TZ)"

# wall seconds and max RSS (MB) of one time -v file
figures() { awk -F': ' '/Elapsed \(wall clock\)/ {n=split($2,t,":"); s=0; for(i=1;i<=n;i++) s=s*60+t[i]; w=s}
                       /Maximum resident set size/ {r=$2/1024} END {printf "%.2f s %.0f MB", w, r}' "$1"; }
strip() { /usr/bin/python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); [j.pop(k,None) for k in ("seconds","pass_seconds")]; print(json.dumps(j,sort_keys=True))' "$1"; }

run() {  # label n_frames mode(plain|N ranks) repeat
  local label=$1 n=$2 mode=$3 rep=$4 xtc=$tmp/tem1_$2.xtc json=$tmp/$1_$2_$4.json
  if [ "$mode" = plain ]; then
    /usr/bin/time -v -o "$tmp/time" "$exe" mol pathlines "$top" "$xtc" --roi "$roi" $extra --json > "$json"
    echo "$label $n frames (run $rep): $(figures "$tmp/time"), pass $(/usr/bin/python3 -c 'import json,sys; print(round(json.load(open(sys.argv[1]))["pass_seconds"],2))' "$json") s"
  else
    /usr/bin/time -v -o "$tmp/time" mpirun --allow-run-as-root --oversubscribe -n "$mode" \
      sh -c '/usr/bin/time -v -o "$0/time.$OMPI_COMM_WORLD_RANK" "$@"' "$tmp" "$exe" mol pathlines "$top" "$xtc" --roi "$roi" $extra --json > "$json"
    local ranks=""
    for r in $(seq 0 $((mode - 1))); do ranks="$ranks rank $r: $(figures "$tmp/time.$r" | sed 's/.* s //');"; done
    echo "$label $n frames (run $rep): $(figures "$tmp/time" | sed 's/ [0-9]* MB$//') (mpirun),$ranks pass $(/usr/bin/python3 -c 'import json,sys; print(round(json.load(open(sys.argv[1]))["pass_seconds"],2))' "$json") s"
  fi
  strip "$json" > "$json.stripped"
  if [ -f "$tmp/ref_$n" ]; then cmp -s "$tmp/ref_$n" "$json.stripped" || { echo "OUTPUT DIFFERS: $label $n"; exit 1; }
  else cp "$json.stripped" "$tmp/ref_$n"; fi
}

# The first open builds and caches the XTC index and fills the page cache: not timed.
"$exe" mol pathlines "$top" "$tmp/tem1_$((250 * frames)).xtc" --roi "$roi" --threads 1 >/dev/null
"$exe" mol pathlines "$top" "$tmp/tem1_$((25 * frames)).xtc" --roi "$roi" --threads 1 >/dev/null
for rep in 1 2; do
  run plain $((25 * frames)) plain "$rep"
  run plain $((250 * frames)) plain "$rep"
  run "mpirun-n1" $((250 * frames)) 1 "$rep"
  run "mpirun-n2" $((250 * frames)) 2 "$rep"
  run "mpirun-n2" $((25 * frames)) 2 "$rep"
done
echo "# paths: $(/usr/bin/python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); print(j["frames"], "frames,", j["molecule_count"], "molecules,", j["path_count"], "paths")' "$tmp/plain_$((250 * frames))_1.json")"
echo "# every run printed the same result (timing keys aside); load now $(cut -d' ' -f1-3 /proc/loadavg)"
