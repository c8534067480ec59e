#!/usr/bin/python3
"""Writes bench/io's other files with VTK itself, from the tet grid make_tet_grid.py wrote:
  OUT/tet.exo   the same 1.25M tetrahedra and point field f as Exodus II (vtkExodusIIWriter)
  OUT/grid.vts  a 101^3-point curvilinear grid (1M hexahedra, a point field), appended, zlib (VTK's default)
  OUT/tet.vtm   the tet grid as a multiblock of 4 .vtu blocks (cells split by id)
usage: make_io_cases.py TET.vtu OUT_DIR"""
import os
import sys
import numpy as np
import vtkmodules.all as vtk
from vtkmodules.util import numpy_support as ns


def read_tets(path):
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def write_exodus(grid, path):
    w = vtk.vtkExodusIIWriter()
    w.SetInputData(grid)
    w.SetFileName(path)
    w.WriteAllTimeStepsOff()
    w.Write()


def write_vts(path, n=101):
    t = np.linspace(0.0, 1.0, n)
    z, y, x = np.meshgrid(t, t, t, indexing="ij")
    # Bent, so that it is truly curvilinear.
    xyz = np.stack([x + 0.05 * np.sin(3 * y), y + 0.05 * np.sin(3 * z), z + 0.05 * np.sin(3 * x)], axis=-1)
    sg = vtk.vtkStructuredGrid()
    sg.SetDimensions(n, n, n)
    pts = vtk.vtkPoints()
    pts.SetData(ns.numpy_to_vtk(xyz.reshape(-1, 3).astype(np.float32), deep=1))
    sg.SetPoints(pts)
    f = ns.numpy_to_vtk((x * y + z).ravel().astype(np.float32), deep=1)
    f.SetName("f")
    sg.GetPointData().AddArray(f)
    w = vtk.vtkXMLStructuredGridWriter()
    w.SetInputData(sg)
    w.SetFileName(path)
    w.SetDataModeToAppended()
    w.EncodeAppendedDataOff()
    w.SetHeaderTypeToUInt64()
    w.Write()


def write_vtm(grid, path, blocks=4):
    mb = vtk.vtkMultiBlockDataSet()
    n = grid.GetNumberOfCells()
    for b in range(blocks):
        ids = vtk.vtkIdList()
        for c in range(b * n // blocks, (b + 1) * n // blocks):
            ids.InsertNextId(c)
        e = vtk.vtkExtractCells()
        e.SetInputData(grid)
        e.SetCellList(ids)
        e.Update()
        block = vtk.vtkUnstructuredGrid()
        block.ShallowCopy(e.GetOutput())
        mb.SetBlock(b, block)
    w = vtk.vtkXMLMultiBlockDataWriter()
    w.SetInputData(mb)
    w.SetFileName(path)
    w.SetDataModeToAppended()
    w.EncodeAppendedDataOff()
    w.SetHeaderTypeToUInt64()
    w.Write()


def main():
    tets, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    grid = read_tets(tets)
    if not os.path.exists(os.path.join(out, "tet.exo")):
        write_exodus(grid, os.path.join(out, "tet.exo"))
    if not os.path.exists(os.path.join(out, "grid.vts")):
        write_vts(os.path.join(out, "grid.vts"))
    if not os.path.exists(os.path.join(out, "tet.vtm")):
        write_vtm(grid, os.path.join(out, "tet.vtm"))


if __name__ == "__main__":
    main()
