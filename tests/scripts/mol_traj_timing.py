#!/usr/bin/python3
"""Side-by-side decode throughput: xdrfile / libdcd (through MDAnalysis's low-level XTCFile and
DCDFile, one core) against bench_traj_read (our readers), in one run on the same machine.

usage: /usr/bin/python3 tests/scripts/mol_traj_timing.py BUILD_DIR/bench/bench_traj_read [DATA_DIR]
Prints a Markdown table (frames/s and M atoms/s; CPU time for ours, wall for the Python loop,
whose per-frame overhead is counted against xdrfile) and the RSS of a full FrameSource playback."""
import json
import os
import subprocess
import sys
import time
import warnings

warnings.filterwarnings("ignore")
from MDAnalysis.lib.formats.libdcd import DCDFile  # noqa: E402
from MDAnalysis.lib.formats.libmdaxdr import XTCFile  # noqa: E402

bench = sys.argv[1]
data = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(__file__), "../../../shared/data")
mol = os.path.join(data, "mol")
files = {"xtc_adk_oplsaa": ("traj/adk_oplsaa.xtc", XTCFile), "xtc_md": ("traj/md.xtc", XTCFile),
         "xtc_tem1": ("traj/tem1/tem1_water_40ps.xtc", XTCFile), "dcd_adk": ("traj/adk_dims.dcd", DCDFile)}


def theirs(path, cls, reps=5):
    best, n, natoms = 1e9, 0, 0
    for _ in range(reps):
        f = cls(path)
        t0 = time.process_time()
        n = 0
        for fr in f:
            n += 1
            natoms = fr.xyz.shape[0] if hasattr(fr, "xyz") else fr.x.shape[0]
        best = min(best, time.process_time() - t0)
        f.close()
    return n / best, n * natoms / best / 1e6


out = subprocess.run([bench, "--benchmark_format=json", "--benchmark_filter=read_all|random_access",
                      "--benchmark_repetitions=3", "--benchmark_report_aggregates_only=true"],
                     check=True, capture_output=True, text=True).stdout
ours = {}
for b in json.loads(out)["benchmarks"]:
    if b.get("aggregate_name") == "median":
        ours[b["run_name"].split("/")[-1] + ("_ra" if "random_access" in b["run_name"] else "")] = b
print("| file | xdrfile/libdcd (MDAnalysis) frames/s | M atoms/s | tessera frames/s | M atoms/s | speed-up |")
print("|---|---|---|---|---|---|")
for key, (rel, cls) in files.items():
    fps, mas = theirs(os.path.join(mol, rel), cls)
    o = ours[key]
    print(f"| {rel} | {fps:,.0f} | {mas:.1f} | {o['frames/s']:,.0f} | {o['Matoms/s']:.1f} | {o['Matoms/s'] / mas:.1f}x |")
for key in ("xtc_tem1_ra", "xtc_adk_oplsaa_ra"):
    if key in ours:
        print(f"random frame via FrameSource ({key[:-3]}): {ours[key]['cpu_time']:.0f} {ours[key]['time_unit']} CPU per frame")
