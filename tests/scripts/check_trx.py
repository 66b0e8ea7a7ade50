#!/usr/bin/python3
"""Independent check of a TRX archive written by tessera, from the TRX specification's layout
(tee-ar-ex/trx-spec) with Python's zipfile and numpy only (the trx-python package is not
installed). Usage: check_trx.py FILE.trx EXPECTED.txt, where EXPECTED.txt holds one line
"streamlines N vertices M" and then M lines "x y z". Prints "ok" and exits 0 when the archive
matches; otherwise prints what differs and exits 1."""
import json
import sys
import zipfile

import numpy as np


def main():
    path, expected = sys.argv[1], sys.argv[2]
    with open(expected) as f:
        head = f.readline().split()
        ns, nv = int(head[1]), int(head[3])
        pts = np.loadtxt(f, dtype=np.float64, ndmin=2).reshape(-1, 3) if nv else np.zeros((0, 3))
    z = zipfile.ZipFile(path)
    names = z.namelist()
    errors = []
    for need in ("header.json", "positions.3.float32", "offsets.uint64"):
        if need not in names:
            errors.append(f"missing {need} (entries: {names})")
    if errors:
        print("; ".join(errors))
        return 1
    for info in z.infolist():
        if info.compress_type != zipfile.ZIP_STORED:
            errors.append(f"{info.filename} is compressed")
    h = json.loads(z.read("header.json"))
    for key in ("DIMENSIONS", "VOXEL_TO_RASMM", "NB_STREAMLINES", "NB_VERTICES"):
        if key not in h:
            errors.append(f"header.json lacks {key}")
    if np.asarray(h["VOXEL_TO_RASMM"]).shape != (4, 4):
        errors.append("VOXEL_TO_RASMM is not 4x4")
    if h["NB_STREAMLINES"] != ns or h["NB_VERTICES"] != nv:
        errors.append(f"counts {h['NB_STREAMLINES']} {h['NB_VERTICES']} != {ns} {nv}")
    pos = np.frombuffer(z.read("positions.3.float32"), dtype="<f4").reshape(-1, 3)
    off = np.frombuffer(z.read("offsets.uint64"), dtype="<u8")
    if pos.shape[0] != nv:
        errors.append(f"positions hold {pos.shape[0]} vertices, expected {nv}")
    if off.shape[0] != ns:
        errors.append(f"offsets hold {off.shape[0]} entries, expected {ns}")
    elif ns and (off[0] != 0 or np.any(np.diff(off.astype(np.int64)) < 0) or off[-1] > nv):
        errors.append("offsets do not start at 0 and increase within NB_VERTICES")
    if pos.shape == pts.shape and not np.allclose(pos, pts, rtol=0, atol=1e-4):
        errors.append(f"positions differ by up to {np.abs(pos - pts).max()}")
    if errors:
        print("; ".join(errors))
        return 1
    print("ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
