#!/usr/bin/python3
"""Compare `tessera mol pathlines` with an independent MDAnalysis computation on TEM-1.

For spheres of radius 6 and 8 A around Ser70 OG (PQR resid 45, atom index 716) at its frame-0
position (a fixed point), MDAnalysis decides per frame which water oxygens (resname SOL, name OW)
lie within r of the point, with the periodic minimum image of
MDAnalysis.lib.distances.distance_array(..., box=ts.dimensions); visits are maximal runs of
consecutive frames inside. The set of molecules that enter and every visit's [first, last] frame
must equal tessera's --json output exactly. Both timings are printed (not asserted).
Usage: mol_solvent_oracle.py TESSERA_EXE SHARED_DATA_DIR
"""
import json
import os
import subprocess
import sys
import time
import warnings

import numpy as np

warnings.filterwarnings("ignore")
import MDAnalysis as mda  # noqa: E402
from MDAnalysis.lib import distances  # noqa: E402

OG_INDEX = 716
RADII = (6.0, 8.0)


def visits_from_inside(inside):
    """inside: frames x molecules bool -> {column: [[first, last], ...]}"""
    out = {}
    frames = inside.shape[0]
    for m in np.nonzero(inside.any(axis=0))[0]:
        col = inside[:, m]
        runs, start = [], None
        for f in range(frames):
            if col[f] and start is None:
                start = f
            if not col[f] and start is not None:
                runs.append([start, f - 1])
                start = None
        if start is not None:
            runs.append([start, frames - 1])
        out[int(m)] = runs
    return out


def main():
    exe, data = sys.argv[1], sys.argv[2]
    top = os.path.join(data, "mol/traj/tem1/tem1_water.pqr")
    traj = os.path.join(data, "mol/traj/tem1/tem1_water_40ps.xtc")
    u = mda.Universe(top, traj)
    og = u.atoms[OG_INDEX]
    assert og.name == "OG" and og.resid == 45 and og.resname == "SER", (og.name, og.resid, og.resname)
    u.trajectory[0]
    centre = og.position.astype(np.float64).copy()
    oxygens = u.select_atoms("resname SOL and name OW")
    resids = oxygens.resids

    failures = 0
    for r in RADII:
        t0 = time.perf_counter()
        rows = []
        for ts in u.trajectory:
            d = distances.distance_array(centre[None, :].astype(np.float32), oxygens.positions, box=ts.dimensions)[0]
            rows.append(d <= r)
        inside = np.array(rows)
        want = {int(resids[m]): v for m, v in visits_from_inside(inside).items()}
        t_mda = time.perf_counter() - t0

        spec = "sphere %.6f %.6f %.6f %g" % (centre[0], centre[1], centre[2], r)
        t0 = time.perf_counter()
        p = subprocess.run([exe, "mol", "pathlines", top, traj, "--roi", spec, "--json"], capture_output=True, text=True)
        t_tessera = time.perf_counter() - t0
        if p.returncode != 0:
            print("FAIL r=%g: tessera exited %d: %s" % (r, p.returncode, p.stderr.strip()))
            failures += 1
            continue
        j = json.loads(p.stdout)
        got = {int(m["resid"]): m["visits"] for m in j["molecules"]}
        nvisits = sum(len(v) for v in want.values())
        ok = got == want and j["frames"] == inside.shape[0] and j["path_count"] == nvisits
        if not ok:
            failures += 1
            only_t = sorted(set(got) - set(want))
            only_m = sorted(set(want) - set(got))
            diff = [k for k in sorted(set(got) & set(want)) if got[k] != want[k]]
            print("FAIL r=%g: only tessera %s, only MDAnalysis %s, visits differ for %s" % (r, only_t[:10], only_m[:10], diff[:10]))
            for k in diff[:5]:
                print("  resid %d: tessera %s MDAnalysis %s" % (k, got[k], want[k]))
        print("r=%g A: %d frames, %d molecules, %d visits, entries %d exits %d, mean residence %.3f ps: %s"
              % (r, j["frames"], len(want), nvisits, j["entries"], j["exits"], j["mean_residence_ps"], "equal" if ok else "DIFFERENT"))
        print("  timing: MDAnalysis per-frame loop (read + distance_array) %.3f s; tessera whole command %.3f s (%.1fx), "
              "in-process %.3f s, streaming pass (read + track) %.3f s (%.1fx)"
              % (t_mda, t_tessera, t_mda / t_tessera, j["seconds"], j["pass_seconds"], t_mda / max(j["pass_seconds"], 1e-9)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
