#!/usr/bin/python3
"""Writes nibabel's world (RAS mm) coordinates of the shared EuDX_small_25.trk, one streamline per
line block, as the reference the .trk reader test compares against. Run from the repository root:
  /usr/bin/python3 tests/unit/dti_io/data/make_trk_reference.py /work/shared/data/dti/dipy_small_25/EuDX_small_25.trk \
      > tests/unit/dti_io/data/eudx_small_25_world.txt
Format: "# streamlines N", then for each streamline "n <count>" and <count> lines "x y z"."""
import sys

import nibabel as nib

trk = nib.streamlines.load(sys.argv[1])
print(f"# nibabel {nib.__version__} world coordinates of {sys.argv[1].split('/')[-1]}")
print(f"streamlines {len(trk.streamlines)}")
for s in trk.streamlines:
    print(f"n {len(s)}")
    for p in s:
        print(f"{p[0]:.9g} {p[1]:.9g} {p[2]:.9g}")
