#!/usr/bin/python3
"""Writes the benchmark grid the way the peer measurements made it, with VTK itself:
a 64^3-point image on the unit cube, split by vtkDataSetTriangleFilter into 5 tets per
voxel (1,250,235 tets, 262,144 points), float32 points, point field `f`, saved as an
appended raw .vtu with UInt64 headers.   usage: make_tet_grid.py OUT.vtu [POINTS_PER_AXIS]
"""
import sys
import numpy as np
import vtkmodules.all as vtk
from vtkmodules.util import numpy_support as ns

GAUSS = [(0.30, 0.35, 0.40, 0.18, 1.00), (0.70, 0.60, 0.55, 0.15, 0.80), (0.45, 0.75, 0.25, 0.12, 0.60)]


def field(x, y, z):
    f = np.zeros_like(x)
    for cx, cy, cz, s, a in GAUSS:
        f += a * np.exp(-((x - cx) ** 2 + (y - cy) ** 2 + (z - cz) ** 2) / (2 * s * s))
    f += 0.15 * np.sin(2 * np.pi * 3 * x) * np.cos(2 * np.pi * 2 * y) * np.sin(2 * np.pi * 2.5 * z)
    return f.astype(np.float32)


def main():
    out = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 64
    img = vtk.vtkImageData()
    img.SetDimensions(n, n, n)
    img.SetSpacing(1.0 / (n - 1), 1.0 / (n - 1), 1.0 / (n - 1))
    t = np.linspace(0.0, 1.0, n)
    z, y, x = np.meshgrid(t, t, t, indexing="ij")
    arr = ns.numpy_to_vtk(field(x.ravel(), y.ravel(), z.ravel()), deep=1)
    arr.SetName("f")
    img.GetPointData().SetScalars(arr)
    tri = vtk.vtkDataSetTriangleFilter()
    tri.SetInputData(img)
    tri.Update()
    ug = vtk.vtkUnstructuredGrid()
    ug.ShallowCopy(tri.GetOutput())
    pts = vtk.vtkPoints()
    pts.SetData(ns.numpy_to_vtk(ns.vtk_to_numpy(ug.GetPoints().GetData()).astype(np.float32), deep=1))
    ug.SetPoints(pts)
    w = vtk.vtkXMLUnstructuredGridWriter()
    w.SetFileName(out)
    w.SetInputData(ug)
    w.SetDataModeToAppended()
    w.EncodeAppendedDataOff()
    w.SetCompressorTypeToNone()
    w.SetHeaderTypeToUInt64()
    assert w.Write() == 1
    print("%s: %d cells, %d points" % (out, ug.GetNumberOfCells(), ug.GetNumberOfPoints()), file=sys.stderr)


if __name__ == "__main__":
    main()
