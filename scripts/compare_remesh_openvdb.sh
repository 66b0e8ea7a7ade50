#!/bin/sh
# Quad remeshing side by side (docs/remesh_openvdb.md, docs/performance.md "Remeshing: OpenVDB
# side by side"): OpenVDB 10's meshToLevelSet (signed) and meshToUnsignedDistanceField (unsigned,
# isosurface at half a voxel) + volumeToMesh (bench_openvdb_remesh, built with
# -DTESSERA_BENCH_OPENVDB=ON) and `tessera fe remesh` on the same parts, all measured by
# fe::measure_remesh. Both tools take the part's median element edge as voxel size (tessera's
# refine_lost, refine_creases and refine_quads, which halve it, and the grid tries are off for a
# like-for-like voxel). Prints two
# markdown tables (figures, angle histogram); the JSON of every run stays in BUILD_DIR/compare_remesh_openvdb/.
#   scripts/compare_remesh_openvdb.sh [BUILD_DIR] [SHARED_DATA_DIR]
set -eu
build=${1:-build}
here=$(dirname "$0")/..
data=${2:-$here/../shared/data}/fe
out=$build/compare_remesh_openvdb
mkdir -p "$out"
: >"$out/order.txt"  # the runs in the order below, for the tables
vdb=$build/bench/bench_openvdb_remesh
[ -x "$vdb" ] || { echo "no $vdb: configure with -DTESSERA_BENCH_OPENVDB=ON" >&2; exit 1; }

# deck, then its parts (0: the whole model as one part)
cases="$data/cgal__mech-holes-shark.off:0
$here/data/samples/beer_can_mesh.k:1,2
$data/pynastran__W1000BOstat.dat:1,6,12
$data/pynastran__ISat_Dploy_Sm.dat:1,7,38"

echo "$cases" | while IFS=: read -r deck parts; do
  name=$(basename "${deck%.*}")
  ext=${deck##*.}
  for part in $(echo "$parts" | tr , ' '); do
    sel=""
    [ "$part" != 0 ] && sel="--part $part"
    echo "== $name part $part" >&2
    echo "$name $part" >>"$out/order.txt"
    for mode in signed unsigned; do
      # shellcheck disable=SC2086
      "$vdb" "$deck" $sel --mode "$mode" --json --write "$out/$name.$part.openvdb_$mode.off" >"$out/$name.$part.openvdb_$mode.json"
    done
    # shellcheck disable=SC2086
    if ! "$build/tessera" fe remesh "$deck" -o "$out/$name.$part.remeshed.$ext" $sel --json --refine-lost false --refine-creases false --refine-quads false --grid-tries 1 --new-part "$out/$name.$part.tessera.off" \
        >"$out/$name.$part.tessera.json"; then
      echo "tessera fe remesh failed on $name part $part" >&2
      rm -f "$out/$name.$part.tessera.json"
    fi
  done
done

python3 - "$out" <<'EOF'
import glob, json, os, sys
out = sys.argv[1]
order = [tuple(l.split()) for l in open(os.path.join(out, "order.txt")) if l.strip()]
tools = ["openvdb_signed", "openvdb_unsigned", "tessera"]
runs = []
for name, part in order:
    for tool in tools:
        p = os.path.join(out, "%s.%s.%s.json" % (name, part, tool))
        if os.path.exists(p):
            runs.append(((name, int(part), tool), json.load(open(p))))
# the input part's shells and boundary edges, from the OpenVDB runs (tessera does not report them)
inputs = {k[:2]: (j["input_shells"], j["input_boundary_edges"]) for k, j in runs if "input_shells" in j}
def num(v, fmt):
    return "-" if v is None else fmt % v
print("| part (shells, boundary edges) | tool | voxel | quads | trias | quad % | min / max angle | out of range | Hausdorff new→old / old→new | boundary edges | boundary distance | pieces | time s | volume MiB | peak RSS MiB |")
print("| --- | --- | ---: | ---: | ---: | ---: | --- | ---: | --- | ---: | ---: | ---: | ---: | ---: | ---: |")
for (name, part, tool), j in runs:
    total = j["quads"] + j["trias"]
    h = j.get("hausdorff")
    haus = "-" if h is None else "%.3g / %.3g" % tuple(h)
    angles = "-" if total == 0 else "%.1f / %.1f" % (j["min_angle"], j["max_angle"])
    # tessera's remesh_seconds includes its own measure_remesh; OpenVDB's is volume + mesh (best of 3)
    secs = j["remesh_seconds"]
    shells, rim = inputs.get((name, part), ("?", "?"))
    print("| %s %s (%s, %s) | %s | %.3g | %d | %d | %s | %s | %d | %s | %d | %s | %s | %.3f | %.1f | %.0f |" % (
        name.split("__")[-1], "all" if part == 0 else part, shells, rim, tool.replace("_", " "), j["voxel_size"], j["quads"], j["trias"],
        num(100.0 * j["quads"] / total if total else None, "%.1f"), angles, j["out_of_range"], haus,
        j["boundary_edges"], num(j.get("boundary_distance") if j["boundary_edges"] else None, "%.3g"),
        num(j.get("components"), "%d"), secs, j["memory_mib"], j["peak_rss_mib"]))
print()
print("Corner angles, % of all corners per range (from the 10-degree angle_histogram):")
print()
edges = [(0, 3, "<30"), (3, 6, "30-60"), (6, 8, "60-80"), (8, 10, "80-100"), (10, 12, "100-120"), (12, 15, "120-150"), (15, 18, ">150")]
print("| part | tool | " + " | ".join(e[2] for e in edges) + " |")
print("| --- | --- |" + " ---: |" * len(edges))
for (name, part, tool), j in runs:
    hist = j["angle_histogram"]
    n = sum(hist)
    cells = ["-" if n == 0 else "%.1f" % (100.0 * sum(hist[a:b]) / n) for a, b, _ in edges]
    print("| %s %s | %s | %s |" % (name.split("__")[-1], "all" if part == 0 else part, tool.replace("_", " "), " | ".join(cells)))
EOF
