#!/usr/bin/python3
"""Independent MDAnalysis oracle for `tessera mol filter --distance` (docs/solvent_filters.md).

On TEM-1 in water (PQR charges and radii, 200-frame XTC with a triclinic cell) it computes, for a
few frames, the waters with any atom within D = 3 Å of the protein's vdW surface: MDAnalysis
capped_distance between the water atoms and the `protein` atoms with the frame's box (minimum
image), minus each protein atom's PQR radius. The sets of water resids must equal what
`tessera mol filter TOP TRAJ --distance 3 --no-ions --json` reports for those frames; a pair
within 1e-3 Å of the threshold may differ (float32 vs float64) and is reported, not failed.
Run with Debian's /usr/bin/python3 (python3-mdanalysis): ARGV tessera-exe shared-data-dir."""
import json
import os
import subprocess
import sys
import warnings

warnings.filterwarnings("ignore")
import numpy as np  # noqa: E402
import MDAnalysis as mda  # noqa: E402
from MDAnalysis.lib.distances import capped_distance  # noqa: E402

exe, data = sys.argv[1], sys.argv[2]
tem1 = os.path.join(data, "mol", "traj", "tem1")
top, traj = os.path.join(tem1, "tem1_water.pqr"), os.path.join(tem1, "tem1_water_40ps.xtc")
D = 3.0
FRAMES = [0, 1, 57, 123, 199]
TOL = 1e-3

u = mda.Universe(top, traj)
protein = u.select_atoms("protein")
water_names = {"SOL", "WAT", "HOH", "TIP3", "TIP4", "SPC"}
water = u.select_atoms("resname " + " ".join(sorted(water_names)))
radii = protein.radii.astype(np.float64)
reach = D + float(radii.max())

out = subprocess.run([exe, "mol", "filter", top, traj, "--distance", str(D), "--no-ions", "--json", "--threads", "2"],
                     capture_output=True, text=True)
if out.returncode != 0:
    sys.exit("tessera mol filter failed (%d): %s" % (out.returncode, out.stderr))
ours = {f["frame"]: f for f in json.loads(out.stdout)}
if len(ours) != len(u.trajectory):
    sys.exit("tessera reported %d frames, MDAnalysis reads %d" % (len(ours), len(u.trajectory)))

failures, borderline = [], 0
for fi in FRAMES:
    ts = u.trajectory[fi]
    pairs, dist = capped_distance(water.positions, protein.positions, max_cutoff=reach, box=ts.dimensions)
    surface = dist - radii[pairs[:, 1]]
    best = {}
    for (w, _), s in zip(pairs, surface):
        r = int(water[w].resid)
        best[r] = min(best.get(r, np.inf), s)
    expected = {r for r, s in best.items() if s <= D}
    mine = set(ours[fi]["resids"])
    if len(mine) != len(ours[fi]["resids"]):
        failures.append("frame %d: tessera lists a resid twice" % fi)
    if ours[fi]["molecules"] != water.n_residues:
        failures.append("frame %d: %d solvent molecules, MDAnalysis has %d waters" % (fi, ours[fi]["molecules"], water.n_residues))
    diff = mine ^ expected
    hard = [r for r in diff if abs(best.get(r, np.inf) - D) > TOL]
    borderline += len(diff) - len(hard)
    if hard:
        failures.append("frame %d: %d waters differ (tessera %d, MDAnalysis %d), e.g. resid %s at %.4f Å" %
                        (fi, len(hard), len(mine), len(expected), hard[0], best.get(hard[0], np.inf)))
    if fi == 0:  # the test must exercise the minimum image: plain distances give another set
        pp, pd = capped_distance(water.positions, protein.positions, max_cutoff=reach)
        plain = {int(water[w].resid) for (w, a), s in zip(pp, pd - radii[pp[:, 1]]) if s <= D}
        if plain == expected:
            failures.append("frame 0: plain and periodic distances give the same waters; the cell is not exercised")
        print("frame   0 without the cell: %d waters (the periodic images add %d)" % (len(plain), len(expected - plain)))
    print("frame %3d: %d waters within %.1f Å of the protein surface (tessera %d, %d differ at the threshold)" %
          (fi, len(expected), D, len(mine), len(diff) - len(hard)))

if failures:
    print("\n".join(failures))
    sys.exit(1)
print("ok: %d frames agree with MDAnalysis (%d borderline)" % (len(FRAMES), borderline))
