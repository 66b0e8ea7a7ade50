#!/usr/bin/python3
"""Independent reference for the deviation map: VTK 9's vtkImplicitPolyDataDistance (exact
closest point on the cells through a cell locator), unsigned.

Usage: vtk_distance.py IN OUT
IN  (little-endian): int64 nv, int64 nt, int64 nq, nv*3 float64 vertices, nt*3 int64 triangles,
    nq*3 float64 query points
OUT: nq float64 distances
"""
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray


def main(src, dst):
    raw = open(src, "rb").read()
    nv, nt, nq = np.frombuffer(raw, dtype="<i8", count=3)
    off = 24
    verts = np.frombuffer(raw, dtype="<f8", count=nv * 3, offset=off).reshape(-1, 3)
    off += nv * 24
    tris = np.frombuffer(raw, dtype="<i8", count=nt * 3, offset=off).reshape(-1, 3)
    off += nt * 24
    query = np.frombuffer(raw, dtype="<f8", count=nq * 3, offset=off).reshape(-1, 3)
    pts = vtk.vtkPoints()
    pts.SetDataTypeToDouble()
    pts.SetData(numpy_to_vtk(verts.copy(), deep=1, array_type=vtk.VTK_DOUBLE))
    cells = vtk.vtkCellArray()
    offsets = numpy_to_vtkIdTypeArray(np.arange(0, nt * 3 + 1, 3, dtype=np.int64), deep=1)
    conn = numpy_to_vtkIdTypeArray(tris.reshape(-1).astype(np.int64).copy(), deep=1)
    cells.SetData(offsets, conn)
    poly = vtk.vtkPolyData()
    poly.SetPoints(pts)
    poly.SetPolys(cells)
    dist = vtk.vtkImplicitPolyDataDistance()
    dist.SetInput(poly)
    out = np.array([abs(dist.EvaluateFunction(*q)) for q in query], dtype="<f8")
    open(dst, "wb").write(out.tobytes())


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
