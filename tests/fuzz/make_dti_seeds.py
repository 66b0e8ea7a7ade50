#!/usr/bin/python3
"""Writes the small seed inputs of the io/dti fuzz targets (tests/fuzz/corpus/dti_trk, dti_nrrd,
dti_nifti): synthetic files, a few hundred bytes each, one per header variant the readers
handle. Run from the repository root: /usr/bin/python3 tests/fuzz/make_dti_seeds.py"""
import os
import struct

import numpy as np

ROOT = "tests/fuzz/corpus"


def trk(order=b"RAS", endian="<", tracks=((0, 0, 0), (1, 2, 3), (4, 5, 6)), affine=None, scalars=0, props=0):
    affine = np.eye(4, dtype="f4") * np.array([2, 2, 2, 1], dtype="f4") if affine is None else affine
    h = bytearray(1000)
    h[0:6] = b"TRACK\0"
    struct.pack_into(endian + "3h", h, 6, 10, 10, 10)
    struct.pack_into(endian + "3f", h, 12, 2, 2, 2)
    struct.pack_into(endian + "h", h, 36, scalars)
    struct.pack_into(endian + "h", h, 238, props)
    struct.pack_into(endian + "16f", h, 440, *affine.astype("f4").ravel())
    h[948:948 + len(order)] = order
    struct.pack_into(endian + "3i", h, 988, 2, 2, 1000)
    body = bytearray()
    for n in (len(tracks), 1):
        body += struct.pack(endian + "i", n)
        for p in tracks[:n]:
            body += struct.pack(endian + "3f", *p) + struct.pack(endian + f"{scalars}f", *([0.5] * scalars))
        body += struct.pack(endian + f"{props}f", *([1.0] * props))
    return bytes(h + body)


def nrrd(header, data):
    return header.encode() + b"\n\n" + data.astype("<f4").tobytes()


def nifti(shape, data, intent=0):
    import nibabel as nib
    img = nib.Nifti1Image(data.astype("f4").reshape(shape, order="F"), np.diag([2.0, 2.0, 2.0, 1.0]))
    img.header["intent_code"] = intent
    return img.to_bytes()


def main():
    seeds = {
        "dti_trk/ras_le.trk": trk(),
        "dti_trk/ras_be.trk": trk(endian=">"),
        "dti_trk/las_flip.trk": trk(order=b"LAS"),
        "dti_trk/scalars_props.trk": trk(scalars=2, props=1),
        "dti_trk/oblique.trk": trk(order=b"PLS", affine=np.array([[0, -2, 0, 20], [-1.94, 0, -0.49, 25], [-0.49, 0, 1.94, 12], [0, 0, 0, 1]], "f4")),
    }
    t = np.tile(np.array([1, 1.7e-3, 1e-4, 0, 3e-4, 0, 3e-4], "f4"), 8)
    seeds["dti_nrrd/masked_ras.nrrd"] = nrrd(
        "NRRD0005\ntype: float\ndimension: 4\nspace: right-anterior-superior\nsizes: 7 2 2 2\n"
        "space directions: none (2,0,0) (0,2,0) (0,0,2)\nkinds: 3D-masked-symmetric-matrix space space space\n"
        "endian: little\nencoding: raw\nspace origin: (1,2,3)\nmeasurement frame: (1,0,0) (0,1,0) (0,0,1)", t)
    seeds["dti_nrrd/lps_last.nrrd"] = nrrd(
        "NRRD0004\ntype: float\ndimension: 4\nspace: left-posterior-superior\nsizes: 2 2 2 6\n"
        "space directions: (2,0,0) (0,2,0) (0,0,3) none\nkinds: space space space 3D-symmetric-matrix\n"
        "endian: little\nencoding: raw\nspace origin: (10,20,30)\nmeasurement frame: (0,1,0) (-1,0,0) (0,0,1)",
        np.repeat(np.array([3e-3, 5e-4, 2e-4, 2e-3, 1e-4, 1e-3], "f4"), 8))
    seeds["dti_nrrd/scalar.nrrd"] = nrrd(
        "NRRD0005\ntype: float\ndimension: 3\nspace: right-anterior-superior\nsizes: 2 2 2\n"
        "space directions: (2,0,0) (0,2,0) (0,0,2)\nkinds: space space space\nendian: little\nencoding: raw\n"
        "space origin: (0,0,0)", np.arange(8, dtype="f4"))
    seeds["dti_nifti/tensor.nii"] = nifti((2, 2, 2, 1, 6), np.repeat(np.array([1.7e-3, 1e-4, 3e-4, 0, 0, 3e-4], "f4"), 8), 1005)
    seeds["dti_nifti/scalar.nii"] = nifti((2, 2, 2), np.arange(8, dtype="f4"))
    for name, data in seeds.items():
        os.makedirs(os.path.join(ROOT, os.path.dirname(name)), exist_ok=True)
        with open(os.path.join(ROOT, name), "wb") as f:
            f.write(data)


if __name__ == "__main__":
    main()
