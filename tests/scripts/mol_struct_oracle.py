#!/usr/bin/python3
"""Compare `tessera mol info/select` with MDAnalysis (and gemmi for mmCIF) on real files.

Checks per file: atom and residue counts, coordinates of every atom (1e-3 A), PSF/PQR charges and
masses where the format has them, and the atom count of each selection in SELECTIONS, written in
tessera's syntax and translated to MDAnalysis syntax by translate().
Usage: mol_struct_oracle.py TESSERA_EXE SHARED_DATA_DIR
"""
import json
import re
import subprocess
import sys
import warnings

import numpy as np

warnings.filterwarnings("ignore")
import MDAnalysis as mda  # noqa: E402

EXE, DATA = sys.argv[1], sys.argv[2]
failures = []

WATER = "HOH WAT H2O SOL TIP3 TIP4 SPC T3P"
IONS = "NA NA+ SOD K POT CL CL- CLA MG CA ZN"
SIDECHAIN_EXCL = "N CA C O H HN HA HA2 HA3 H1 H2 H3 HT1 HT2 HT3 OXT OT1 OT2 OC1 OC2"


def translate(sel, hydrogen_by_name):
    """tessera selection -> MDAnalysis selection (only the constructs used below)."""
    s = f" {sel} "
    # MDAnalysis' around takes the whole rest as its argument: bracket it. Non-periodic, like ours.
    s = re.sub(r"within ([0-9.]+) of \(([^()]*)\)", r"((around \1 (\2)) or (\2))", s)
    s = re.sub(r"resid (\d+) to (\d+)", r"resid \1:\2", s)
    s = re.sub(r"\bchain ", "chainID ", s)
    s = re.sub(r"\bserial ", "id ", s)
    s = re.sub(r"\b(x|y|z) ([<>]=?) ", r"prop \1 \2 ", s)
    s = re.sub(r"\bbeta ([<>]=?) ", r"prop tempfactor \1 ", s)
    s = re.sub(r"\bcharge ([<>]=?) ", r"prop charge \1 ", s)
    s = re.sub(r"\bwater\b", f"(resname {WATER})", s)
    s = re.sub(r"\bion\b", f"(resname {IONS} and not protein)", s)
    s = re.sub(r"\bsidechain\b", f"(protein and not name {SIDECHAIN_EXCL})", s)
    s = re.sub(r"\bhydrogen\b", "(name H* [1-9]H*)" if hydrogen_by_name else "(element H)", s)
    return s.strip()


COMMON = [
    "all", "protein", "backbone", "name CA", "not protein", "water", "ion", "sidechain",
    "protein and not backbone", "resid 10 to 20", "resname GLY ALA and name CA",
    "hydrogen", "not hydrogen and protein", "x < 20", "x >= 20 and y < 30", "name C*",
    "same residue as (name SG)", "within 5 of (resid 12 and name CA)",
    "within 3.5 of (resname LYS and name NZ) and water", "index 0 to 99", "serial 5 to 50",
]
FILES = [
    # path, topology format kwarg, has chains, hydrogen by name, extra selections
    ("mol/pdb/1crn.pdb", {}, True, False, ["chain A and resid 1 to 4", "beta > 10", "element S"]),
    ("mol/pdb/1aon.pdb.gz", {}, True, False, ["chain A", "chain B C and name CA", "beta > 50",
                                               "within 6 of (resname ADP)", "element O and not protein"]),
    ("mol/traj/cobrotoxin.pdb", {}, False, True, ["beta > 0.5"]),
    ("mol/traj/adk_oplsaa.gro", {}, False, True, []),
    ("mol/traj/adk_oplsaa.pqr", {}, False, True, ["charge > 0.5", "charge < -0.5"]),
    ("mol/traj/tem1/tem1_water_40ps.gro", {}, False, True, ["within 6 of (resid 68 and name OG) and water"]),
    ("mol/traj/tem1/tem1_water.pqr", {}, False, True, ["charge > 0.3"]),
    ("mol/traj/adk.psf", {}, False, True, ["charge > 0.3"]),
]
COORD_SELS = ("x <", "x >=", "within")


def tessera(*args):
    r = subprocess.run([EXE, "mol", *args, "--json"], capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"tessera mol {' '.join(args)}: rc={r.returncode} {r.stderr.strip()}")
    return json.loads(r.stdout)


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL", what)


def compare_file(rel, kwargs, has_chains, h_by_name, extra):
    path = f"{DATA}/{rel}"
    u = mda.Universe(path, **kwargs)
    info = tessera("info", path)
    dump = tessera("select", path, "all", "--dump")
    n = len(u.atoms)
    check(info["atoms"] == n, f"{rel}: atoms {info['atoms']} vs MDAnalysis {n}")
    check(info["residues"] == len(u.residues), f"{rel}: residues {info['residues']} vs {len(u.residues)}")
    if has_chains:
        check(info["chains"] == len(set(u.atoms.chainIDs)), f"{rel}: chains {info['chains']} vs {len(set(u.atoms.chainIDs))}")
    has_xyz = dump["has_coordinates"]
    if has_xyz:
        ours = np.array(dump["positions"], dtype=np.float64)
        d = np.abs(ours - u.atoms.positions).max()
        check(d <= 1e-3, f"{rel}: max coordinate difference {d:.2e} A")
    check(dump["names"] == list(u.atoms.names), f"{rel}: atom names differ")
    check(dump["resids"] == [int(x) for x in u.atoms.resids], f"{rel}: resids differ")
    if hasattr(u.atoms, "charges") and (rel.endswith(".pqr") or rel.endswith(".psf")):
        d = np.abs(np.array(dump["charges"]) - u.atoms.charges).max()
        check(d <= 1e-4, f"{rel}: max charge difference {d:.2e} e")
    if rel.endswith(".psf"):
        d = np.abs(np.array(dump["masses"]) - u.atoms.masses).max()
        check(d <= 1e-3, f"{rel}: max mass difference {d:.2e} u")
    if rel.endswith(".pqr") and hasattr(u.atoms, "radii"):
        d = np.abs(np.array(dump["radii"]) - u.atoms.radii).max()
        check(d <= 1e-4, f"{rel}: max radius difference {d:.2e} A")
    sels = [s for s in COMMON + extra
            if (has_xyz or not any(k in s for k in COORD_SELS)) and (has_chains or "chain" not in s)
            and ("beta" not in s or hasattr(u.atoms, "tempfactors"))]
    results = tessera("select", path, *sels)["results"]
    for sel, res in zip(sels, results):
        ours = res["count"]
        mda_sel = translate(sel, h_by_name)
        theirs = len(u.select_atoms(mda_sel, periodic=False))
        check(ours == theirs, f"{rel}: '{sel}' -> {ours}, MDAnalysis '{mda_sel}' -> {theirs}")
    print(f"{rel}: {n} atoms, {len(sels)} selections checked")


def compare_mmcif():
    import gemmi
    path = f"{DATA}/mol/pdb/1CRN.cif"
    st = gemmi.read_structure(path)
    atoms = [a for r in st[0][0] for a in r] if len(st[0]) == 1 else [a for ch in st[0] for r in ch for a in r]
    info = tessera("info", path)
    dump = tessera("select", path, "all", "--dump")
    check(info["atoms"] == len(atoms), f"1CRN.cif: atoms {info['atoms']} vs gemmi {len(atoms)}")
    check(info["residues"] == sum(len(ch) for ch in st[0]), "1CRN.cif: residues vs gemmi")
    ref = np.array([[a.pos.x, a.pos.y, a.pos.z] for a in atoms])
    d = np.abs(np.array(dump["positions"]) - ref).max()
    check(d <= 1e-3, f"1CRN.cif: max coordinate difference {d:.2e} A vs gemmi")
    # Same entry as 1crn.pdb: selections must agree with MDAnalysis on the PDB.
    u = mda.Universe(f"{DATA}/mol/pdb/1crn.pdb")
    sels = ["protein", "backbone", "resid 10 to 20", "within 5 of (resid 12 and name CA)"]
    for sel, res in zip(sels, tessera("select", path, *sels)["results"]):
        ours = res["count"]
        check(ours == len(u.select_atoms(translate(sel, False), periodic=False)), f"1CRN.cif: '{sel}' -> {ours}")


for f in FILES:
    try:
        compare_file(*f)
    except Exception as e:  # a crash in one file is a failure, not an abort
        check(False, f"{f[0]}: {e}")
try:
    compare_mmcif()
except Exception as e:
    check(False, f"1CRN.cif: {e}")

# Periodic within: minimum-image distances in the cell, as MDAnalysis' periodic=True. TEM-1's
# cell is triclinic (a rhombic dodecahedron, angles 60/60/90), so the wrapping is not just per axis.
def compare_periodic():
    path = f"{DATA}/mol/traj/tem1/tem1_water_40ps.gro"
    u = mda.Universe(path)
    pairs = [("water and within 3.5 of protein", "resname SOL and (around 3.5 protein)"),
             ("within 8 of (resname NA CL)", "(around 8 (resname NA CL)) or (resname NA CL)"),
             ("water and within 5 of (resid 26 to 40)", "resname SOL and ((around 5 (resid 26:40)) or (resid 26:40))")]
    res = tessera("select", "--periodic", path, *[p[0] for p in pairs])["results"]
    flat = tessera("select", path, *[p[0] for p in pairs])["results"]
    for (ours_sel, mda_sel), r, f in zip(pairs, res, flat):
        theirs = len(u.select_atoms(mda_sel, periodic=True))
        check(r["count"] == theirs, f"periodic '{ours_sel}' -> {r['count']}, MDAnalysis periodic=True -> {theirs}")
        plain = len(u.select_atoms(mda_sel, periodic=False))
        check(f["count"] == plain, f"'{ours_sel}' -> {f['count']}, MDAnalysis periodic=False -> {plain}")
    print(f"tem1 periodic within: {[r['count'] for r in res]} vs non-periodic {[f['count'] for f in flat]}")


try:
    compare_periodic()
except Exception as e:
    check(False, f"periodic within: {e}")

# Syntax errors name the column.
r = subprocess.run([EXE, "mol", "select", f"{DATA}/mol/pdb/1crn.pdb", "name CA and (resid 5"], capture_output=True, text=True)
check(r.returncode != 0 and "selection:1:21" in r.stderr, f"syntax error column: rc={r.returncode} {r.stderr.strip()}")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
