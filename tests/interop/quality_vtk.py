#!/usr/bin/python3
"""VTK's vtkMeshQuality on a .vtu file: the peer the quality filter's test compares with.

  quality_vtk.py IN.vtu OUT.csv

Writes one line per cell: its VTK type, then the scaled Jacobian, edge ratio, size (volume
or area) and minimum angle (dihedral for tetrahedra, corner for triangles and quads), as
VTK computes them for tetrahedra, hexahedra, triangles and quadrilaterals (other shapes:
whatever VTK gives, unused). Exits with 77 when VTK cannot be imported (a skipped test).
"""
import sys

try:
    import vtk
except ImportError:
    sys.exit(77)

# For each column: the measure for tetrahedra, hexahedra, triangles and quadrilaterals.
# VTK 9.1 has no minimum angle for hexahedra: that entry is a placeholder, unused.
COLUMNS = {
    "scaled_jacobian": ("ScaledJacobian", "ScaledJacobian", "ScaledJacobian", "ScaledJacobian"),
    "edge_ratio": ("EdgeRatio", "EdgeRatio", "EdgeRatio", "EdgeRatio"),
    "size": ("Volume", "Volume", "Area", "Area"),
    "min_angle": ("MinAngle", "Volume", "MinAngle", "MinAngle"),
}


def measure(grid, names):
    quality = vtk.vtkMeshQuality()
    quality.SetInputData(grid)
    for shape, name in zip(("Tet", "Hex", "Triangle", "Quad"), names):
        getattr(quality, f"Set{shape}QualityMeasureTo{name}")()
    quality.Update()
    values = quality.GetOutput().GetCellData().GetArray("Quality")
    return [values.GetValue(i) for i in range(grid.GetNumberOfCells())]


def main(path, out):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    columns = {name: measure(grid, names) for name, names in COLUMNS.items()}
    with open(out, "w") as f:
        f.write("type," + ",".join(COLUMNS) + "\n")
        for i in range(grid.GetNumberOfCells()):
            row = [repr(columns[name][i]) for name in COLUMNS]
            f.write(f"{grid.GetCellType(i)}," + ",".join(row) + "\n")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
