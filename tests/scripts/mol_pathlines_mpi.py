#!/usr/bin/env python3
"""tessera mol pathlines under mpirun with 1, 2 and 3 ranks prints what the plain run prints (JSON
and CSV, timing keys aside), and errors on the ranks give one message and a non-zero exit, never a
hang (docs/pathlines_mpi.md). Exit 77 (ctest: skipped) only when mpirun is missing.
usage: mol_pathlines_mpi.py TESSERA SHARED_DATA"""
import json
import os
import shutil
import struct
import subprocess
import sys
import tempfile

TIMING = {"seconds", "pass_seconds"}


def main():
    exe, data = sys.argv[1], sys.argv[2]
    mpirun = shutil.which("mpirun")
    if not mpirun:
        print("SKIP: mpirun not found (Debian: openmpi-bin)")
        return 77
    top = os.path.join(data, "mol/traj/tem1/tem1_water.pqr")
    xtc = os.path.join(data, "mol/traj/tem1/tem1_water_40ps.xtc")
    if not os.path.exists(xtc):
        print("FAIL: no TEM-1 trajectory at " + xtc)
        return 1
    env = dict(os.environ)
    # Containers: no ptrace single-copy between ranks, and OpenMPI refuses root without these.
    env.setdefault("OMPI_MCA_btl_vader_single_copy_mechanism", "none")
    env.setdefault("OMPI_MCA_rmaps_base_oversubscribe", "1")

    def mpi(n):
        return [mpirun, "--allow-run-as-root", "--oversubscribe", "-n", str(n)]

    def run(cmd):
        try:
            return subprocess.run(cmd, capture_output=True, text=True, timeout=120, env=env)
        except subprocess.TimeoutExpired:
            print("FAIL: hung (120 s): " + " ".join(cmd))
            sys.exit(1)

    failures = []
    tmp = tempfile.mkdtemp(prefix="tessera_mpi_")
    cases = [
        ["--roi", "sphere 61.060005 61.140003 32.25 8"],
        ["--roi", "within 8 of (resid 45 and name OG)", "--extend-frames", "5", "--persist", "3"],
    ]
    for c, args in enumerate(cases):
        csv_plain = os.path.join(tmp, "plain%d.csv" % c)
        plain = run([exe, "mol", "pathlines", top, xtc, *args, "--json", "--csv", csv_plain])
        if plain.returncode != 0:
            failures.append("plain run failed: " + plain.stderr)
            continue
        ref = json.loads(plain.stdout)
        for key in TIMING:
            ref.pop(key, None)
        if ref["path_count"] < 10:
            failures.append("case %d: only %d paths, the comparison would prove little" % (c, ref["path_count"]))
        with open(csv_plain) as f:
            ref_csv = f.read()
        for n in (1, 2, 3):
            csv_mpi = os.path.join(tmp, "mpi%d_%d.csv" % (c, n))
            r = run(mpi(n) + [exe, "mol", "pathlines", top, xtc, *args, "--json", "--csv", csv_mpi])
            if r.returncode != 0:
                failures.append("case %d, %d ranks: exit %d: %s" % (c, n, r.returncode, r.stderr[-2000:]))
                continue
            try:
                got = json.loads(r.stdout)  # one JSON document: only rank 0 prints
            except json.JSONDecodeError as e:
                failures.append("case %d, %d ranks: stdout is not one JSON document (%s)" % (c, n, e))
                continue
            for key in TIMING:
                got.pop(key, None)
            if got != ref:
                diff = [k for k in ref if ref[k] != got.get(k)]
                failures.append("case %d, %d ranks: JSON differs from the plain run in %s" % (c, n, diff))
            with open(csv_mpi) as f:
                if f.read() != ref_csv:
                    failures.append("case %d, %d ranks: CSV differs from the plain run" % (c, n))
            print("case %d, %d ranks: %d molecules, %d paths, identical" % (c, n, got["molecule_count"], got["path_count"]))

    # Errors: one message (rank 0), non-zero exit, no hang.
    sphere = ["--roi", "sphere 61.060005 61.140003 32.25 8"]
    cut = os.path.join(tmp, "cut.xtc")
    with open(xtc, "rb") as f:
        raw = f.read()
    with open(cut, "wb") as f:
        f.write(raw[: len(raw) * 2 // 3])
    # Frame 170's compressed coordinates garbled, its header intact: the index accepts the file,
    # only the rank decoding frame 170 (block [134, 200) of 3) fails, and rank 0 must say so.
    bad = os.path.join(tmp, "bad170.xtc")
    natoms = struct.unpack(">i", raw[4:8])[0]
    starts, at = [], 0
    while (at := raw.find(struct.pack(">ii", 1995, natoms), at)) >= 0:
        starts.append(at)
        at += 1
    garbled = bytearray(raw)
    for k in range(starts[170] + 200, starts[171] - 8, 7):
        garbled[k] = 0xFF
    with open(bad, "wb") as f:
        f.write(garbled)
    for what, cmd, expect in [
        ("one rank's frame fails to decode", mpi(3) + [exe, "mol", "pathlines", top, bad, *sphere, "--json"], "frame 170"),
        ("missing trajectory", mpi(2) + [exe, "mol", "pathlines", top, "/nonexistent/md.xtc", *sphere], "/nonexistent/md.xtc"),
        ("truncated trajectory", mpi(3) + [exe, "mol", "pathlines", top, cut, *sphere, "--json"], "--skip-bad-frames"),
        ("truncated, --skip-bad-frames", mpi(2) + [exe, "mol", "pathlines", top, cut, *sphere, "--skip-bad-frames"], "one process"),
        ("bad ROI", mpi(3) + [exe, "mol", "pathlines", top, xtc, "--roi", "sphere 1 2 3"], "expected \"sphere x y z r\""),
    ]:
        r = run(cmd)
        messages = r.stderr.count("tessera: error:")
        if what.startswith("one rank") and "(rank 2 of 3)" not in r.stderr:
            failures.append("%s: the message does not name rank 2: %s" % (what, r.stderr[-1500:]))
        if r.returncode == 0 or messages != 1 or expect not in r.stderr or r.stdout.strip():
            failures.append("%s: exit %d, %d error messages, stdout %r, stderr: %s" % (what, r.returncode, messages, r.stdout[:200], r.stderr[-1500:]))
        else:
            print("%s: exit %d, one message: %s" % (what, r.returncode, [l for l in r.stderr.splitlines() if "tessera: error:" in l][0]))
    shutil.rmtree(tmp, ignore_errors=True)
    for f in failures:
        print("FAIL: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
