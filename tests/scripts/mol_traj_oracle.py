#!/usr/bin/python3
"""Reference coordinates, boxes, RMSD and RMSF from MDAnalysis for the trajectory tests.

Writes into OUT: <case>.bin (int32 natoms, int32 nframes; per frame float64 time_ps, float32
box[6] (zeros without a cell), float32 xyz[natoms*3] in Å) and manifest.json naming, per case, the
file our reader opens and the reference. Also writes the TRR and multi-frame GRO inputs that the
shared data lacks (converted by MDAnalysis) and RMSD/RMSF references (MDAnalysis.analysis.rms).
Run with Debian's /usr/bin/python3 (python3-mdanalysis)."""
import json
import os
import struct
import sys
import warnings

warnings.filterwarnings("ignore")
import numpy as np  # noqa: E402
import MDAnalysis as mda  # noqa: E402
from MDAnalysis.coordinates.DCD import DCDReader  # noqa: E402
from MDAnalysis.analysis import rms, align  # noqa: E402

data, out = sys.argv[1], sys.argv[2]
mol = os.path.join(data, "mol")
os.makedirs(out, exist_ok=True)
cases = []


def dump(name, traj_path, frames_iter, natoms):
    frames = list(frames_iter)
    with open(os.path.join(out, name + ".bin"), "wb") as f:
        f.write(struct.pack("<ii", natoms, len(frames)))
        for time, box, xyz in frames:
            f.write(struct.pack("<d", float(time)))
            f.write(np.asarray(box if box is not None else np.zeros(6), dtype="<f4").tobytes())
            f.write(np.ascontiguousarray(xyz, dtype="<f4").tobytes())
    cases.append({"name": name, "path": traj_path, "reference": name + ".bin", "atoms": natoms,
                  "frames": len(frames)})


def ts_frames(trajectory):
    for ts in trajectory:
        box = ts.dimensions
        yield ts.time, (None if box is None else box.copy()), ts.positions.copy()


def universe_case(name, top, traj=None):
    u = mda.Universe(top, traj) if traj else mda.Universe(top)
    dump(name, traj or top, ts_frames(u.trajectory), u.atoms.n_atoms)
    return u


P = lambda *p: os.path.join(mol, *p)  # noqa: E731
universe_case("md_xtc", P("traj/md.gro"), P("traj/md.xtc"))
universe_case("adk_oplsaa_xtc", P("traj/adk_oplsaa.gro"), P("traj/adk_oplsaa.xtc"))
u_tem1 = universe_case("tem1_xtc", P("traj/tem1/tem1_water_40ps.gro"), P("traj/tem1/tem1_water_40ps.xtc"))
universe_case("cobrotoxin_xtc", P("traj/cobrotoxin.pdb"), P("traj/cobrotoxin.xtc"))
universe_case("tip3p_xtc", P("traj/tip3p_300K_1ATM.pdb"), P("traj/tip3p_300K_1ATM.xtc"))
u_adk = universe_case("adk_dcd", P("traj/adk.psf"), P("traj/adk_dims.dcd"))
universe_case("nmr_pdb", P("pdb/nmr_neopetrosiamide.pdb"))

for f in ["fixed-atoms", "nopbc", "water", "triclinic-namd", "withpbc", "mrmd_h2so4-32bit-be"]:
    r = DCDReader(P("dcd-cases", f + ".dcd"))
    dump(f.replace("-", "_") + "_dcd", P("dcd-cases", f + ".dcd"), ts_frames(r), r.n_atoms)
# libdcd returns garbage times (~1e-37 ps) for the big-endian CHARMM file: positions are compared,
# times are not (our reader takes DELTA from the header as for the other files).
cases[-1]["time_tolerance_skip"] = True
# MDAnalysis 2.4 cannot read 8-byte record markers; these hold the same frames as the 32-bit file.
for f in ["mrmd_h2so4-64bit-le", "mrmd_h2so4-64bit-be"]:
    cases.append(dict(cases[-1], name=f.replace("-", "_") + "_dcd", path=P("dcd-cases", f + ".dcd"),
                      time_tolerance_skip=True))
# water.pdb (frames separated by END only) holds the frames of water.dcd; MDAnalysis's PDB reader
# rejects it, so the DCD read by MDAnalysis is the reference (PDB rounds to 1e-3 Å).
water = next(c for c in cases if c["name"] == "water_dcd")
cases.append(dict(water, name="water_pdb", path=P("dcd-cases/water.pdb"), time_tolerance_skip=True))

# TRR: md.xtc rewritten by MDAnalysis's TRRWriter, read back by MDAnalysis as reference.
u = mda.Universe(P("traj/md.gro"), P("traj/md.xtc"))
trr = os.path.join(out, "md.trr")
with mda.Writer(trr, u.atoms.n_atoms) as w:
    for ts in u.trajectory[:12]:
        w.write(u.atoms)
universe_case("md_trr", P("traj/md.gro"), trr)

# XTC with <= 9 atoms is stored uncompressed; 2 atoms keep both paths of the reader covered.
small = os.path.join(out, "tiny.xtc")
with mda.Writer(small, 5) as w:
    for ts in u.trajectory[:7]:
        w.write(u.atoms[:5])
ut = mda.Universe(P("traj/md.gro"))
ut = mda.Merge(ut.atoms[:5])
ut.load_new(small)
dump("tiny_xtc", small, ts_frames(ut.trajectory), 5)

# Multi-frame GRO: single-frame GRO files written by MDAnalysis, concatenated; each read back.
u = mda.Universe(P("traj/tip3p_300K_1ATM.pdb"), P("traj/tip3p_300K_1ATM.xtc"))
frames = []
multi = os.path.join(out, "tip3p_multi.gro")
with open(multi, "w") as m:
    for ts in u.trajectory[:6]:
        one = os.path.join(out, "tip3p_one.gro")
        u.atoms.write(one)
        g = mda.Universe(one)
        # No time in these titles: frame index x 1 ps, MDAnalysis's convention for such formats.
        frames.append((float(ts.frame), g.dimensions.copy(), g.atoms.positions.copy()))
        m.write(open(one).read())
dump("tip3p_multi_gro", multi, frames, u.atoms.n_atoms)

# RMSD / RMSF references.
analyses = []
for label, u, sel in [("adk", u_adk, "backbone"), ("tem1", u_tem1, "backbone")]:
    idx = u.select_atoms(sel).indices.tolist()
    ca = u.select_atoms("name CA").indices.tolist()
    R = rms.RMSD(u, select=sel, ref_frame=0).run()
    rmsd = R.results.rmsd[:, 2].tolist()
    raw = rms.RMSF(u.select_atoms("name CA")).run().results.rmsf.tolist()  # no fit
    align.AlignTraj(u, u, select=sel, ref_frame=0, in_memory=True).run()
    fitted = rms.RMSF(u.select_atoms("name CA")).run().results.rmsf.tolist()
    # Thesis §3.4: superimpose on the average conformation (after a first fit to frame 0).
    avg = align.AverageStructure(u, u, select=sel, ref_frame=0).run().results.universe
    align.AlignTraj(u, avg, select=sel, in_memory=True).run()
    to_average = rms.RMSF(u.select_atoms("name CA")).run().results.rmsf.tolist()
    analyses.append({"label": label, "path": u.trajectory.filename if False else None, "selection": idx,
                     "ca": ca, "rmsd": rmsd, "rmsf_nofit": raw, "rmsf_fit": fitted,
                     "rmsf_fit_average": to_average})
analyses[0]["path"] = P("traj/adk_dims.dcd")
analyses[1]["path"] = P("traj/tem1/tem1_water_40ps.xtc")

with open(os.path.join(out, "manifest.json"), "w") as f:
    json.dump({"cases": cases, "analyses": analyses}, f)
print("wrote", len(cases), "cases to", out)
