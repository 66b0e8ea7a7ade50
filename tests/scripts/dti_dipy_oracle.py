#!/usr/bin/python3
"""dipy oracle for the dti module (docs/dti_tracking.md): fits dipy's WLS tensor model to
small_64D and tracks it with dipy's LocalTracking, writing plain text files that test_dti reads.

usage: /usr/bin/python3 dti_dipy_oracle.py <small_64D dir> <out dir>

Files written (voxels in tessera order, i fastest):
  dwi.txt          dims nx ny nz nvol / affine (4 rows) / bvals / bvecs (one x y z per volume) /
                   signal, one line per voxel
  tensors.txt      per voxel: mask Dxx Dxy Dxz Dyy Dyz Dzz (voxel frame, mm^2/s) FA
  streamlines.txt  per streamline: "seed x y z n i j k" (world mm, point count, the seed in voxel
                   index as LocalTracking computes it) then n lines "x y z" (world mm)
  summary.json     counts
"""
import json
import os
import sys

import numpy as np
import nibabel as nib
from dipy.core.gradients import gradient_table
from dipy.core.sphere import Sphere
from dipy.direction.peaks import PeaksAndMetrics
from dipy.io.gradients import read_bvals_bvecs
import dipy.reconst.dti as dti
from dipy.tracking import utils
from dipy.tracking.local_tracking import LocalTracking
from dipy.tracking.stopping_criterion import ThresholdStoppingCriterion


def main():
    src, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    img = nib.load(os.path.join(src, "small_64D.nii"))
    data = np.asarray(img.dataobj, dtype=np.float64)
    affine = img.affine
    bvals, bvecs = read_bvals_bvecs(os.path.join(src, "small_64D.bval"), os.path.join(src, "small_64D.bvec"))
    gtab = gradient_table(bvals, bvecs)
    mask = data[..., gtab.b0s_mask].mean(axis=-1) > 0

    fit = dti.TensorModel(gtab, fit_method="WLS").fit(data, mask=mask)
    quad = fit.quadratic_form  # (..., 3, 3), voxel frame
    fa = np.nan_to_num(fit.fa) * mask
    nx, ny, nz, nv = data.shape

    def voxels():  # tessera order: i fastest
        for k in range(nz):
            for j in range(ny):
                for i in range(nx):
                    yield i, j, k

    with open(os.path.join(out, "dwi.txt"), "w") as f:
        f.write(f"{nx} {ny} {nz} {nv}\n")
        for r in range(4):
            f.write(" ".join(repr(float(x)) for x in affine[r]) + "\n")
        f.write(" ".join(repr(float(b)) for b in bvals) + "\n")
        for g in gtab.bvecs:  # dipy's effective table (the file's NaN b0 vector becomes 0)
            f.write(" ".join(repr(float(x)) for x in g) + "\n")
        for i, j, k in voxels():
            f.write(" ".join(repr(float(x)) for x in data[i, j, k]) + "\n")

    with open(os.path.join(out, "tensors.txt"), "w") as f:
        for i, j, k in voxels():
            q = quad[i, j, k]
            comps = [q[0, 0], q[0, 1], q[0, 2], q[1, 1], q[1, 2], q[2, 2]]
            f.write(f"{int(mask[i, j, k])} " + " ".join(repr(float(c)) for c in comps) + f" {float(fa[i, j, k])!r}\n")

    # Deterministic getter on e1 exactly: one peak per voxel whose sphere vertex is the voxel's own
    # e1 (no sphere discretisation), qa 1 inside the mask; ang_thr = the per-step max angle.
    evecs = fit.evecs
    e1 = np.nan_to_num(evecs[..., :, 0]).reshape(-1, 3)
    norms = np.linalg.norm(e1, axis=1)
    e1[norms == 0] = [1.0, 0.0, 0.0]
    e1 /= np.linalg.norm(e1, axis=1)[:, None]
    pam = PeaksAndMetrics()
    pam.sphere = Sphere(xyz=e1)
    pam.peak_indices = np.where(mask, np.arange(mask.size).reshape(mask.shape), -1)[..., None].astype(np.int32)
    pam.peak_values = mask[..., None].astype(np.float64)
    pam.peak_dirs = e1.reshape(mask.shape + (1, 3))
    pam.ang_thr = 45.0
    pam.qa_thr = 0.5
    pam.total_weight = 0.5

    seeds = utils.seeds_from_mask(fa > 0.3, affine, density=1)
    sc = ThresholdStoppingCriterion(fa, 0.2)
    tracking = LocalTracking(pam, sc, seeds, affine, step_size=0.5, return_all=True, save_seeds=True)
    inv = np.linalg.inv(affine)
    count = 0
    with open(os.path.join(out, "streamlines.txt"), "w") as f:
        for sl, seed in tracking:
            sl = np.asarray(sl)
            seed = np.asarray(seed, dtype=float)
            # LocalTracking's own arithmetic on the seed it was given (one streamline per seed here)
            vox = np.dot(inv[:3, :3], seeds[count]) + inv[:3, 3]
            f.write("seed " + " ".join(repr(float(x)) for x in seed) + f" {len(sl)} " +
                    " ".join(repr(float(x)) for x in vox) + "\n")
            for p in sl:
                f.write(" ".join(repr(float(x)) for x in p) + "\n")
            count += 1
    summary = {"dipy": __import__("dipy").__version__, "masked_voxels": int(mask.sum()),
               "fa_above_0.2": int((fa > 0.2).sum()), "seeds": int(len(seeds)), "streamlines": count}
    with open(os.path.join(out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=1)
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
