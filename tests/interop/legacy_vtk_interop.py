#!/usr/bin/python3
"""strata's legacy VTK reader against VTK's own writer and readers.

Builds an unstructured grid of every linear cell type with point, cell and field data of
many types, writes it with vtkUnstructuredGridWriter as ASCII and BINARY, in the current
file layout (5.1: OFFSETS/CONNECTIVITY) and the classic one (4.2), then for each file checks
  - `strata info --json`: points, cells, cells per type, and each array's components and
    range equal what VTK's vtkUnstructuredGridReader makes of the same file;
  - `strata convert x.vtk x.vtu`, read back with vtkXMLUnstructuredGridReader: points, cell
    types, connectivity and every array's values equal VTK's reading of x.vtk exactly.
Usage: legacy_vtk_interop.py --strata PATH [--keep DIR]
"""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

import vtk

SHAPE_NAMES = {1: "vertex", 3: "line", 5: "triangle", 9: "quad", 10: "tetra", 12: "hexahedron", 13: "wedge",
               14: "pyramid"}


def run(*command):
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"FAIL: {' '.join(command)} exited {result.returncode}\n{result.stdout}\n{result.stderr}")
    return result.stdout


def typed_array(cls, name, components, values):
    a = cls()
    a.SetName(name)
    a.SetNumberOfComponents(components)
    for v in values:
        a.InsertNextValue(v)
    return a


def make_grid():
    grid = vtk.vtkUnstructuredGrid()
    points = vtk.vtkPoints()
    points.SetDataTypeToDouble()
    # A unit cube's corners, an apex above it and a few more points for the other cells.
    coordinates = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1),
                   (0.5, 0.5, 1.75), (2, 0, 0), (2, 1, 0), (2, 0, 1), (2, 1, 1), (3, 0.5, 0.25), (-1, 0.1, 0.2)]
    for p in coordinates:
        points.InsertNextPoint(p)
    grid.SetPoints(points)
    cells = [(vtk.VTK_HEXAHEDRON, [0, 1, 2, 3, 4, 5, 6, 7]), (vtk.VTK_PYRAMID, [4, 5, 6, 7, 8]),
             (vtk.VTK_WEDGE, [1, 2, 9, 5, 6, 11]), (vtk.VTK_TETRA, [9, 10, 2, 12]),
             (vtk.VTK_QUAD, [9, 10, 12, 11]), (vtk.VTK_TRIANGLE, [9, 13, 10]), (vtk.VTK_LINE, [13, 14]),
             (vtk.VTK_VERTEX, [14]), (vtk.VTK_TETRA, [0, 1, 3, 14])]
    for kind, ids in cells:
        grid.InsertNextCell(kind, len(ids), ids)
    n_points, n_cells = len(coordinates), len(cells)

    pd = grid.GetPointData()
    scalars = typed_array(vtk.vtkFloatArray, "temperature", 1, [300 + 1.25 * i for i in range(n_points)])
    pd.SetScalars(scalars)
    velocity = typed_array(vtk.vtkDoubleArray, "velocity", 3,
                           [math.sin(0.1 * k) * 1e3 for k in range(3 * n_points)])
    velocity.SetComponentName(0, "u")  # component names and units go to METADATA blocks
    velocity.SetComponentName(2, "w")
    velocity.GetInformation().Set(vtk.vtkDataArray.UNITS_LABEL(), "m/s")
    pd.SetVectors(velocity)
    normals = typed_array(vtk.vtkFloatArray, "normals", 3, [(k % 3 == 2) * 1.0 for k in range(3 * n_points)])
    pd.SetNormals(normals)
    pd.AddArray(typed_array(vtk.vtkIntArray, "node_id", 1, [1000 - 7 * i for i in range(n_points)]))
    pd.AddArray(typed_array(vtk.vtkUnsignedCharArray, "flag", 1, [i % 3 for i in range(n_points)]))
    pd.AddArray(typed_array(vtk.vtkShortArray, "level", 2, [(-1) ** k * k for k in range(2 * n_points)]))
    pd.AddArray(typed_array(vtk.vtkTypeInt64Array, "big", 1, [2 ** 40 + i for i in range(n_points)]))
    pd.AddArray(typed_array(vtk.vtkUnsignedShortArray, "ushort", 1, [65535 - i for i in range(n_points)]))
    pd.AddArray(typed_array(vtk.vtkSignedCharArray, "schar", 1, [i - 7 for i in range(n_points)]))
    pd.AddArray(typed_array(vtk.vtkBitArray, "mask", 1, [(i * 7) % 3 == 0 for i in range(n_points)]))
    pd.AddArray(typed_array(vtk.vtkUnsignedLongArray, "ulong", 1, [2 ** 50 + 3 * i for i in range(n_points)]))
    pd.SetGlobalIds(typed_array(vtk.vtkIdTypeArray, "gid", 1, [100 + i for i in range(n_points)]))
    names = vtk.vtkStringArray()  # read past by strata: its fields are numeric
    names.SetName("label")
    for i in range(n_points):
        names.InsertNextValue(f"node {i}" if i % 4 else "")
    pd.AddArray(names)

    cd = grid.GetCellData()
    cd.SetScalars(typed_array(vtk.vtkIntArray, "material", 1, [3 * i - 4 for i in range(n_cells)]))
    cd.SetVectors(typed_array(vtk.vtkFloatArray, "flux", 3, [0.5 * k - 3 for k in range(3 * n_cells)]))
    cd.SetTensors(typed_array(vtk.vtkDoubleArray, "stress", 9, [1.0 / (k + 1) for k in range(9 * n_cells)]))
    cd.AddArray(typed_array(vtk.vtkUnsignedIntArray, "owner", 1, [4000000000 + i for i in range(n_cells)]))

    grid.GetFieldData().AddArray(typed_array(vtk.vtkDoubleArray, "time", 1, [12.5]))
    return grid


def write_legacy(grid, path, binary, version):
    writer = vtk.vtkUnstructuredGridWriter()
    writer.SetInputData(grid)
    writer.SetFileName(path)
    if binary:
        writer.SetFileTypeToBinary()
    if version is not None:
        writer.SetFileVersion(version)
    writer.Write()


def read_legacy(path):
    reader = vtk.vtkUnstructuredGridReader()
    reader.SetFileName(path)
    reader.ReadAllScalarsOn()
    reader.ReadAllVectorsOn()
    reader.ReadAllNormalsOn()
    reader.ReadAllTensorsOn()
    reader.ReadAllFieldsOn()
    reader.Update()
    return reader.GetOutput()


def read_vtu(path):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def arrays(attributes):
    """The numeric arrays by name (string arrays are not data arrays, and strata skips them)."""
    found = [attributes.GetAbstractArray(i) for i in range(attributes.GetNumberOfArrays())]
    return {a.GetName(): a for a in found if isinstance(a, vtk.vtkDataArray)}


def values(array):
    """Exact values: GetValue (integers of any width), except for chars, which Python sees as str."""
    n, nc = array.GetNumberOfTuples(), array.GetNumberOfComponents()
    if array.GetDataType() in (vtk.VTK_CHAR, vtk.VTK_SIGNED_CHAR):
        return [array.GetComponent(t, c) for t in range(n) for c in range(nc)]
    return [array.GetValue(k) for k in range(n * nc)]


def is_real(array):
    return array.GetDataType() in (vtk.VTK_FLOAT, vtk.VTK_DOUBLE)


def close(a, b):
    return a == b or abs(a - b) <= 1e-6 * max(abs(a), abs(b))


def check_info(strata, path, grid):
    info = json.loads(run(strata, "info", path, "--json"))
    problems = []
    if info["points"] != grid.GetNumberOfPoints():
        problems.append(f"points {info['points']} != VTK's {grid.GetNumberOfPoints()}")
    if info["cells"] != grid.GetNumberOfCells():
        problems.append(f"cells {info['cells']} != VTK's {grid.GetNumberOfCells()}")
    shapes = {}
    for c in range(grid.GetNumberOfCells()):
        name = SHAPE_NAMES[grid.GetCellType(c)]
        shapes[name] = shapes.get(name, 0) + 1
    if info["shapes"] != shapes:
        problems.append(f"shapes {info['shapes']} != VTK's {shapes}")
    fields = {(f["name"], f["association"]): f for f in info["fields"]}
    for association, attributes in (("point", grid.GetPointData()), ("cell", grid.GetCellData()),
                                    ("global", grid.GetFieldData())):
        for name, array in arrays(attributes).items():
            f = fields.pop((name, association), None)
            if f is None:
                problems.append(f"{association} array {name} missing from strata info")
                continue
            lo, hi = array.GetRange(-1 if array.GetNumberOfComponents() > 1 else 0)
            if f["components"] != array.GetNumberOfComponents() or not (close(f["range"][0], lo) and
                                                                        close(f["range"][1], hi)):
                problems.append(f"{association} {name}: strata {f['components']} x {f['range']}, "
                                f"VTK {array.GetNumberOfComponents()} x {[lo, hi]}")
    if fields:
        problems.append(f"strata has arrays VTK does not: {sorted(fields)}")
    return problems


def check_round_trip(strata, path, grid):
    vtu = path[:-4] + ".vtu"
    run(strata, "convert", path, vtu)
    back = read_vtu(vtu)
    problems = []
    if back.GetNumberOfPoints() != grid.GetNumberOfPoints() or back.GetNumberOfCells() != grid.GetNumberOfCells():
        return [f"sizes {back.GetNumberOfPoints()}/{back.GetNumberOfCells()} != "
                f"{grid.GetNumberOfPoints()}/{grid.GetNumberOfCells()}"]
    for p in range(grid.GetNumberOfPoints()):
        if back.GetPoint(p) != grid.GetPoint(p):
            problems.append(f"point {p}: {back.GetPoint(p)} != {grid.GetPoint(p)}")
    for c in range(grid.GetNumberOfCells()):
        a, b = vtk.vtkIdList(), vtk.vtkIdList()
        grid.GetCellPoints(c, a)
        back.GetCellPoints(c, b)
        ids_a = [a.GetId(k) for k in range(a.GetNumberOfIds())]
        ids_b = [b.GetId(k) for k in range(b.GetNumberOfIds())]
        if back.GetCellType(c) != grid.GetCellType(c) or ids_a != ids_b:
            problems.append(f"cell {c}: type {back.GetCellType(c)} {ids_b} != {grid.GetCellType(c)} {ids_a}")
    for label, mine, theirs in (("point", back.GetPointData(), grid.GetPointData()),
                                ("cell", back.GetCellData(), grid.GetCellData()),
                                ("field", back.GetFieldData(), grid.GetFieldData())):
        got = arrays(mine)
        for name, expected in arrays(theirs).items():
            array = got.get(name)
            if array is None:
                problems.append(f"{label} array {name} missing from the .vtu")
                continue
            if array.GetNumberOfComponents() != expected.GetNumberOfComponents():
                problems.append(f"{label} {name}: {array.GetNumberOfComponents()} components, "
                                f"expected {expected.GetNumberOfComponents()}")
            # strata keeps bit arrays as bytes (0 or 1).
            size = 1 if expected.GetDataType() == vtk.VTK_BIT else expected.GetDataTypeSize()
            if array.GetDataTypeSize() != size or is_real(array) != is_real(expected):
                problems.append(f"{label} {name}: {array.GetDataTypeAsString()} for VTK's "
                                f"{expected.GetDataTypeAsString()}")
            if values(array) != values(expected):
                problems.append(f"{label} {name}: values differ: {values(array)[:6]} vs {values(expected)[:6]}")
    return problems


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--strata", required=True)
    parser.add_argument("--keep", help="write the files here and keep them")
    args = parser.parse_args()
    work = args.keep or tempfile.mkdtemp(prefix="strata_legacy_interop_")
    os.makedirs(work, exist_ok=True)
    grid = make_grid()
    variants = [("ascii", False, None), ("binary", True, None)]
    if hasattr(vtk.vtkUnstructuredGridWriter, "SetFileVersion"):
        variants += [("ascii42", False, 42), ("binary42", True, 42)]
    else:
        print("note: this VTK cannot write the classic (4.2) layout; only 5.1 files are checked")
    passed = failed = 0
    for label, binary, version in variants:
        path = os.path.join(work, f"grid_{label}.vtk")
        write_legacy(grid, path, binary, version)
        reference = read_legacy(path)
        problems = check_info(args.strata, path, reference) + check_round_trip(args.strata, path, reference)
        if problems:
            failed += 1
            print(f"FAIL {label}:\n  " + "\n  ".join(problems[:20]))
        else:
            passed += 1
            print(f"ok   {label}: {reference.GetNumberOfCells()} cells, "
                  f"{reference.GetPointData().GetNumberOfArrays()} point and "
                  f"{reference.GetCellData().GetNumberOfArrays()} cell arrays match VTK")
    if not args.keep:
        shutil.rmtree(work)
    print(f"{passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
