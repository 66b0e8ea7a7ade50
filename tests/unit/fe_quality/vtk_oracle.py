#!/usr/bin/python3
"""Independent reference for the element metrics: VTK 9's vtkMeshQuality (Verdict), double points.

Usage: vtk_oracle.py IN OUT
IN  (little-endian): int64 nq, int64 nt, nq*4*3 float64 quad corners, nt*3*3 float64 triangle corners
OUT: nq*8 float64 (edge_ratio, min_angle, max_angle, warpage, skew, taper, scaled_jacobian from VTK,
     diagonal ratio from numpy) then
     nt*5 float64 (edge_ratio, min_angle, max_angle, scaled_jacobian from VTK, median ratio from numpy)
Distortion is not a Verdict metric (Verdict's "distortion" is a Jacobian measure), so the thesis'
diagonal ratio and our triangle median ratio are computed here with numpy from the same corners.
"""
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy

QUAD = ["EdgeRatio", "MinAngle", "MaxAngle", "Warpage", "Skew", "Taper", "ScaledJacobian"]
TRIA = ["EdgeRatio", "MinAngle", "MaxAngle", "ScaledJacobian"]


def measure(corners, k, names, setter):
    n = corners.shape[0]
    if n == 0:
        return np.zeros((0, len(names)))
    pts = vtk.vtkPoints()
    pts.SetDataTypeToDouble()
    pts.SetData(numpy_to_vtk(corners.reshape(-1, 3).copy(), deep=1, array_type=vtk.VTK_DOUBLE))
    cells = vtk.vtkCellArray()
    offsets = numpy_to_vtkIdTypeArray(np.arange(0, n * k + 1, k, dtype=np.int64), deep=1)
    conn = numpy_to_vtkIdTypeArray(np.arange(n * k, dtype=np.int64), deep=1)
    cells.SetData(offsets, conn)
    poly = vtk.vtkPolyData()
    poly.SetPoints(pts)
    poly.SetPolys(cells)
    out = np.empty((n, len(names)))
    for i, name in enumerate(names):
        q = vtk.vtkMeshQuality()
        q.SetInputData(poly)
        getattr(q, setter + name)()
        q.Update()
        out[:, i] = vtk_to_numpy(q.GetOutput().GetCellData().GetArray("Quality"))
    return out


def main():
    raw = open(sys.argv[1], "rb").read()
    nq, nt = np.frombuffer(raw[:16], dtype="<i8")
    data = np.frombuffer(raw[16:], dtype="<f8")
    quads = data[: nq * 12].reshape(nq, 4, 3)
    trias = data[nq * 12: nq * 12 + nt * 9].reshape(nt, 3, 3)
    rq = measure(quads, 4, QUAD, "SetQuadQualityMeasureTo")
    rt = measure(trias, 3, TRIA, "SetTriangleQualityMeasureTo")
    d = np.stack([np.linalg.norm(quads[:, 2] - quads[:, 0], axis=1), np.linalg.norm(quads[:, 3] - quads[:, 1], axis=1)])
    rq = np.column_stack([rq, d.min(axis=0) / d.max(axis=0)])
    # Median from each corner to the midpoint of the opposite side.
    m = np.stack([np.linalg.norm(0.5 * (trias[:, (k + 1) % 3] + trias[:, (k + 2) % 3]) - trias[:, k], axis=1)
                  for k in range(3)])
    rt = np.column_stack([rt, m.min(axis=0) / m.max(axis=0)])
    with open(sys.argv[2], "wb") as f:
        f.write(rq.astype("<f8").tobytes())
        f.write(rt.astype("<f8").tobytes())


if __name__ == "__main__":
    main()
