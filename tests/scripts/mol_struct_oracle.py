#!/usr/bin/python3
"""Compare `tessera mol info/select` with MDAnalysis (and gemmi for mmCIF) on real files.

Checks per file: atom and residue counts, coordinates of every atom (1e-3 A), PSF/PQR charges and
masses where the format has them, and the selected atom INDICES of each selection in SELECTIONS,
written in tessera's syntax and translated to MDAnalysis syntax by translate().

MDAnalysis 2.4 (Debian python3-mdanalysis) has no `water`, `ion`, `sidechain` or `hydrogen`
keyword, so those four are judged by sets built here from MDAnalysis's own data, never from
tessera's name lists: elements from the file's element column or MDAnalysis's name guesser
(guess_atom_element, which calls TIP4P's massless site DUMMY), bonds from the topology or
MDAnalysis's guess_bonds, residues and `protein` / `nucleic` from MDAnalysis. Definitions:
  hydrogen  element H
  water     a residue outside protein/nucleic made of one O, at most two H and DUMMY sites
  ion       a one-atom residue outside protein/nucleic/water whose element forms monatomic ions
  sidechain atoms of a protein residue bonded to its CB through atoms other than N, CA and C
            (CB included); bonds from the PSF, else MDAnalysis's distance rule inside the residue
Where the two languages differ on purpose (docs/selection.md, "Differences from MDAnalysis"), the
case is listed in KNOWN_DIFFERENCES with its reason and compared as documented.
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
from MDAnalysis.lib.distances import distance_array  # noqa: E402
from MDAnalysis.topology import tables  # noqa: E402
from MDAnalysis.topology.guessers import guess_atom_element  # noqa: E402

EXE, DATA = sys.argv[1], sys.argv[2]
failures = []

ION_ELEMENTS = {"LI", "NA", "K", "RB", "CS", "MG", "CA", "SR", "BA", "MN", "FE", "CO", "NI", "CU", "ZN", "CD",
                "F", "CL", "BR", "I"}


def elements_of(u):
    """Element per atom, upper case: the file's column where it has one, else MDAnalysis's guess."""
    if hasattr(u.atoms, "elements"):
        col = [e.strip().upper() for e in u.atoms.elements]
        if all(col):
            return np.array(col)
    return np.array([guess_atom_element(n).upper() for n in u.atoms.names])


def keyword_groups(u, full_bonds=False, box=None):
    """AtomGroups for the keywords MDAnalysis 2.4 lacks, built from MDAnalysis's data alone."""
    el = elements_of(u)
    hydrogen = u.atoms[el == "H"]
    polymer = u.select_atoms("protein or nucleic")
    water_idx, ion_idx = [], []
    for res in u.residues:
        if res.atoms[0] in polymer:
            continue
        e = list(el[res.atoms.indices])
        heavy = [x for x in e if x not in ("H", "DUMMY")]
        if heavy == ["O"] and e.count("H") <= 2:
            water_idx.extend(res.atoms.indices)
        elif len(e) == 1 and e[0] in ION_ELEMENTS:
            ion_idx.extend(res.atoms.indices)
    protein = u.select_atoms("protein")
    side = set()
    for res in protein.residues:
        atoms = res.atoms
        names = list(atoms.names)
        if full_bonds:  # PSF: the topology's bonds inside the residue
            local = {a: k for k, a in enumerate(atoms.indices)}
            pairs = [(local[b.atoms.indices[0]], local[b.atoms.indices[1]]) for b in atoms.bonds
                     if b.atoms.indices[0] in local and b.atoms.indices[1] in local]
        else:
            # MDAnalysis's bond rule (d < f * (r_i + r_j), its vdW radii) inside the residue only;
            # f = 0.6 instead of guess_bonds' 0.55 so the stretched S-C bonds of low-resolution
            # crystal structures (1AON MET CE-SD, 2.0 A) still count.
            # Minimum-image distances: MD frames cut residues at the cell's faces (adk_oplsaa GLU44).
            r = np.array([tables.vdwradii.get(e, 1.5) for e in el[atoms.indices]])
            d = distance_array(atoms.positions, atoms.positions, box=box)
            ii, jj = np.nonzero(np.triu(d < 0.6 * (r[:, None] + r[None, :]), 1))
            pairs = list(zip(ii, jj))
        nb = {}
        for i, j in pairs:
            nb.setdefault(i, []).append(j)
            nb.setdefault(j, []).append(i)
        todo = [k for k, n in enumerate(names) if n == "CB"]
        seen = set()
        while todo:
            k = todo.pop()
            if k in seen or names[k] in ("N", "CA", "C"):
                continue
            seen.add(k)
            todo.extend(nb.get(k, []))
        side.update(int(atoms.indices[k]) for k in seen)
    return {"hydrogen": hydrogen, "water": u.atoms[sorted(water_idx)], "ion": u.atoms[sorted(ion_idx)],
            "sidechain": u.atoms[sorted(side)]}


def translate(sel):
    """tessera selection -> MDAnalysis selection (only the constructs used below)."""
    s = f" {sel} "
    # MDAnalysis' around takes the whole rest as its argument: bracket it. `within` includes its
    # inner selection (VMD), `around` does not: add it back. Non-periodic, like ours by default.
    s = re.sub(r"within ([0-9.]+) of \(([^()]*)\)", r"((around \1 (\2)) or (\2))", s)
    s = re.sub(r"resid (\d+) to (\d+)", r"resid \1:\2", s)
    s = re.sub(r"\bchain ", "chainID ", s)
    s = re.sub(r"\bserial ", "id ", s)
    s = re.sub(r"\b(x|y|z) ([<>]=?) ", r"prop \1 \2 ", s)
    s = re.sub(r"\bbeta ([<>]=?) ", r"prop tempfactor \1 ", s)
    s = re.sub(r"\bcharge ([<>]=?) ", r"prop charge \1 ", s)
    for k in ("water", "ion", "sidechain", "hydrogen"):
        s = re.sub(rf"\b{k}\b", f"(group {k})", s)
    return s.strip()


COMMON = [
    "all", "protein", "backbone", "name CA", "not protein", "water", "ion", "sidechain",
    "protein and not backbone", "resid 10 to 20", "resname GLY ALA and name CA",
    "hydrogen", "not hydrogen and protein", "x < 20", "x >= 20 and y < 30", "name C*",
    "same residue as (name SG)", "within 5 of (resid 12 and name CA)",
    "within 3.5 of (resname LYS and name NZ) and water", "index 0 to 99", "serial 5 to 50",
]
FILES = [
    # path, topology format kwarg, has chains, cell for bond guessing (PQR has none), extra selections
    ("mol/pdb/1crn.pdb", {}, True, None, ["chain A and resid 1 to 4", "beta > 10", "element S"]),
    ("mol/pdb/1aon.pdb.gz", {}, True, None, ["chain A", "chain B C and name CA", "beta > 50",
                                              "within 6 of (resname ADP)", "element O and not protein"]),
    ("mol/traj/cobrotoxin.pdb", {}, False, None, ["beta > 0.5"]),
    ("mol/traj/adk_oplsaa.gro", {}, False, None, []),
    # frame 0 of adk_oplsaa.gro, whose residues the cell's faces cut: take that file's cell
    ("mol/traj/adk_oplsaa.pqr", {}, False, "mol/traj/adk_oplsaa.gro", ["charge > 0.5", "charge < -0.5"]),
    ("mol/traj/tem1/tem1_water_40ps.gro", {}, False, None, ["within 6 of (resid 68 and name OG) and water"]),
    ("mol/traj/tem1/tem1_water.pqr", {}, False, "mol/traj/tem1/tem1_water_40ps.gro", ["charge > 0.3"]),
    ("mol/traj/adk.psf", {}, False, None, ["charge > 0.3"]),
]
COORD_SELS = ("x <", "x >=", "within")
# (file, selection) -> (the MDAnalysis selection it is compared with instead, why): the cases
# where the languages differ on purpose (docs/selection.md, "Differences from MDAnalysis").
KNOWN_DIFFERENCES = {
    ("mol/traj/adk.psf", "serial 5 to 50"): (
        "id 4:49", "MDAnalysis 2.4 numbers PSF atoms 0..n-1 (ids); `serial` is the file's atom number, 1..n in adk.psf"),
}


def tessera(*args):
    r = subprocess.run([EXE, "mol", *args, "--json"], capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"tessera mol {' '.join(args)}: rc={r.returncode} {r.stderr.strip()}")
    return json.loads(r.stdout)


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL", what)


def compare_file(rel, kwargs, has_chains, box_from, extra):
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
            if (has_xyz or not any(k in s for k in COORD_SELS)) and (has_chains or not re.search(r"\bchain\b", s))
            and ("beta" not in s or hasattr(u.atoms, "tempfactors"))]
    results = tessera("select", path, *sels)["results"]
    check(len(results) == len(sels), f"{rel}: {len(results)} results for {len(sels)} selections")
    box = mda.Universe(f"{DATA}/{box_from}").dimensions if box_from else (u.dimensions if has_xyz else None)
    groups = keyword_groups(u, full_bonds=rel.endswith(".psf"), box=box)
    for sel, res in zip(sels, results):
        known = KNOWN_DIFFERENCES.get((rel, sel))
        compare_indices(rel, sel, res, u, groups, mda_sel=known[0] if known else None)
    print(f"{rel}: {n} atoms, {len(sels)} selections checked by index")


def compare_indices(rel, sel, res, u, groups, periodic=False, mda_sel=None):
    ours = np.array(res["indices"], dtype=np.int64)
    check(res["count"] == len(ours), f"{rel}: '{sel}' count {res['count']} but {len(ours)} indices")
    mda_sel = mda_sel or translate(sel)
    theirs = u.select_atoms(mda_sel, periodic=periodic, **groups).indices
    only_ours, only_theirs = np.setdiff1d(ours, theirs), np.setdiff1d(theirs, ours)
    if len(only_ours) or len(only_theirs) or len(ours) != len(theirs):
        def show(idx):
            return ", ".join(f"{i} {u.atoms[i].resname}{u.atoms[i].resid}:{u.atoms[i].name}" for i in idx[:5])
        check(False, f"{rel}: '{sel}' -> {len(ours)}, MDAnalysis '{mda_sel}' -> {len(theirs)}; "
                     f"only ours {len(only_ours)} [{show(only_ours)}], only MDAnalysis {len(only_theirs)} [{show(only_theirs)}]")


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
    # Same entry as 1crn.pdb: selections must agree with MDAnalysis on the PDB, atom for atom.
    u = mda.Universe(f"{DATA}/mol/pdb/1crn.pdb")
    groups = keyword_groups(u)
    sels = ["protein", "backbone", "sidechain", "resid 10 to 20", "within 5 of (resid 12 and name CA)"]
    results = tessera("select", path, *sels)["results"]
    check(len(results) == len(sels), f"1CRN.cif: {len(results)} results for {len(sels)} selections")
    for sel, res in zip(sels, results):
        compare_indices("1CRN.cif", sel, res, u, groups)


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
    check(len(res) == len(pairs) and len(flat) == len(pairs), "periodic: result count differs from selection count")
    for (ours_sel, mda_sel), r, f in zip(pairs, res, flat):
        compare_indices("tem1 periodic", ours_sel, r, u, {}, periodic=True, mda_sel=mda_sel)
        compare_indices("tem1 plain", ours_sel, f, u, {}, periodic=False, mda_sel=mda_sel)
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
