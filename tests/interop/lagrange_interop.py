#!/usr/bin/python3
"""strata's Lagrange cells (VTK types 68-73), the biquadratic-quadratic hexahedron (33) and
subdivision levels above 1, against VTK 9.1 on files the test makes with VTK.

Each block of cells takes its nodes from VTK's own parametric coordinates of the cell
(vtkLagrange*::GetParametricCoords), so the node order is VTK's by construction; they are
bent onto a cylindrical shell (nonlinear_interop.bend) or mapped onto a patch of a spherical
shell (one face of a cubed sphere, radius 1 to 2), whose boundary and mid-radius sphere have
analytic areas. For each: `strata info` cell and point counts (at level 1 a Lagrange cell is
the linear cells of its lattice, on its own nodes: the points are VTK's), boundary areas
(lengths in 2D) against vtkDataSetSurfaceFilter at the same NonlinearSubdivisionLevel within
1 %, contours against vtkContourFilter (level 1) or the analytic sphere (level 2) within 1 %.
HigherOrderDegrees (quadrilaterals, hexahedra and wedges of other orders along their axes),
the legacy writer, a two-piece .pvtu at level 2 (the pieces' wall must weld), and the cost of
the levels (a quadratic tet is 8^L tets at level L). Bad cells (a point count no order gives,
HigherOrderDegrees that disagree with it, the Lagrange pyramid VTK 9.1 cannot draw) exit 2
naming the file and the cell.
Usage: lagrange_interop.py --strata PATH [--workdir DIR] [--part blocks|sphere|levels]
"""
import argparse
import json
import math
import os
import sys
import tempfile
import time

import vtk

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import nonlinear_interop as nl  # noqa: E402

CLASSES = {68: "vtkLagrangeCurve", 69: "vtkLagrangeTriangle", 70: "vtkLagrangeQuadrilateral",
           71: "vtkLagrangeTetra", 72: "vtkLagrangeHexahedron", 73: "vtkLagrangeWedge"}


def node_count(vtk_type, d):
    p, q, r = d
    return {68: p + 1, 69: (p + 1) * (p + 2) // 2, 70: (p + 1) * (q + 1), 71: (p + 1) * (p + 2) * (p + 3) // 6,
            72: (p + 1) * (q + 1) * (r + 1), 73: (p + 1) * (p + 2) // 2 * (r + 1)}[vtk_type]


def sub_cells(vtk_type, d):
    """Linear cells of one cell's lattice (level 1)."""
    p, q, r = d
    return {68: p, 69: p * p, 70: p * q, 71: p ** 3, 72: p * q * r, 73: p * p * r}[vtk_type]


def parametric(vtk_type, d):
    """VTK's parametric coordinates of the nodes of a Lagrange cell of degrees d."""
    cell = getattr(vtk, CLASSES[vtk_type])()
    n = node_count(vtk_type, d)
    if vtk_type in (70, 72):
        cell.SetOrder(*d[:2 if vtk_type == 70 else 3])
    elif vtk_type == 73:
        cell.SetOrder(d[0], d[1], d[2], n)
    cell.GetPointIds().SetNumberOfIds(n)
    cell.GetPoints().SetNumberOfPoints(n)
    for i in range(n):
        cell.GetPointIds().SetId(i, i)
        cell.GetPoints().SetPoint(i, 0, 0, 0)
    cell.Initialize()
    pc = cell.GetParametricCoords()
    return [tuple(pc[3 * i:3 * i + 3]) for i in range(n)]


def block_cells(vtk_type, d, cells_per_axis, params=None):
    """The unit block's cells of `vtk_type`: (nodes as block coordinates in [0, 1]^3). Squares
    are split into two triangles (the second turned half round), cubes into six Kuhn tets or
    two wedges; `params` are the nodes' parametric coordinates (default: VTK's Lagrange ones)."""
    params = params or parametric(vtk_type, d)
    n = cells_per_axis
    flat = vtk_type in (68, 69, 70)
    out = []
    for a in range(n):
        for b in range(1 if vtk_type == 68 else n):
            for c in range(1 if flat else n):
                o = (a / n, b / n, c / n)
                h = 1 / n

                def affine(origin, axes):
                    return [tuple(origin[k] + sum(p[m] * axes[m][k] for m in range(3)) for k in range(3)) for p in params]
                x, y, z = (h, 0, 0), (0, h, 0), (0, 0, h)
                if vtk_type in (68, 70, 72, 33):
                    out.append(affine(o, (x, y, z)))
                elif vtk_type in (69, 73):
                    far = (o[0] + h, o[1] + h, o[2])
                    # (r along y, s along x, as nonlinear_interop lays its triangles: positive wedges)
                    out.append(affine(o, (y, x, z)))
                    out.append(affine(far, ((0, -h, 0), (-h, 0, 0), z)))
                else:  # 71: six Kuhn tets per cube, conforming across cubes
                    for order in ((0, 1, 2), (0, 2, 1), (1, 0, 2), (1, 2, 0), (2, 0, 1), (2, 1, 0)):
                        v = [o]
                        for k in order:
                            v.append(tuple(v[-1][m] + (h if m == k else 0) for m in range(3)))
                        e = [tuple(v[i][m] - v[0][m] for m in range(3)) for i in (1, 2, 3)]
                        det = (e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1])
                               - e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0])
                               + e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]))
                        if det < 0:
                            v[1], v[2] = v[2], v[1]
                        out.append(affine(v[0], [tuple(v[i][m] - v[0][m] for m in range(3)) for i in (1, 2, 3)]))
    return out


def cylinder(p):
    """Block -> a quarter of a cylindrical shell (radius 1 to 2), as nonlinear_interop bends."""
    return nl.bend(tuple(4.0 * nl.N * v for v in p), True)


def sphere_patch(p):
    """Block -> one face of a cubed spherical shell: radius 1 + z, equiangular in x and y."""
    a, b = (2 * p[0] - 1) * math.pi / 4, (2 * p[1] - 1) * math.pi / 4
    d = (1, math.tan(a), math.tan(b))
    norm = math.sqrt(sum(v * v for v in d))
    return tuple((1 + p[2]) * v / norm for v in d)


# The sphere patch's boundary (outer and inner sixth of a sphere, four flat walls, each an
# annular sector of angle 2 atan(1/sqrt 2)) and its mid-radius sphere (radius 1.5).
SPHERE_BOUNDARY = 4 * math.pi / 6 * (1 + 4) + 4 * 0.5 * 2 * math.atan(1 / math.sqrt(2)) * (4 - 1)
SPHERE_CONTOUR = 4 * math.pi / 6 * 1.5 ** 2


def make_grid(vtk_type, cells, mapping, degrees=None):
    """A vtkUnstructuredGrid of `cells` (block coordinates per node), nodes shared by position,
    with the fields nonlinear_interop checks (linear, distance, cell_number) and radius."""
    grid, points, index = vtk.vtkUnstructuredGrid(), vtk.vtkPoints(), {}
    points.SetDataTypeToDouble()
    fields = {name: vtk.vtkDoubleArray() for name in ("linear", "distance", "radius")}
    for name, array in fields.items():
        array.SetName(name)
    for cell in cells:
        ids = []
        for p in cell:
            key = tuple(round(v * 720720) for v in p)
            if key not in index:
                q = mapping(p)
                index[key] = points.InsertNextPoint(q)
                fields["linear"].InsertNextValue(1 + p[0] + 2 * p[1] - p[2])
                fields["distance"].InsertNextValue(math.dist(q, (-0.3, -0.2, -0.1)))
                fields["radius"].InsertNextValue(math.sqrt(sum(v * v for v in q)))
            ids.append(index[key])
        grid.InsertNextCell(vtk_type, len(ids), ids)
    grid.SetPoints(points)
    for array in fields.values():
        grid.GetPointData().AddArray(array)
    number = vtk.vtkIntArray()
    number.SetName("cell_number")
    for c in range(grid.GetNumberOfCells()):
        number.InsertNextValue(c)
    grid.GetCellData().AddArray(number)
    if degrees:
        hod = vtk.vtkIntArray()
        hod.SetName("HigherOrderDegrees")
        hod.SetNumberOfComponents(3)
        for _ in range(grid.GetNumberOfCells()):
            hod.InsertNextTuple3(*degrees)
        grid.GetCellData().SetHigherOrderDegrees(hod)
    return grid


def vtk_min_volume(grid):
    """The smallest volume of VTK's own linear sub-cells of `grid` (vtkCell::Triangulate)."""
    smallest = math.inf
    ids, points = vtk.vtkIdList(), vtk.vtkPoints()
    for c in range(grid.GetNumberOfCells()):
        grid.GetCell(c).Triangulate(0, ids, points)
        for t in range(ids.GetNumberOfIds() // 4):
            smallest = min(smallest, vtk.vtkTetra.ComputeVolume(*(points.GetPoint(4 * t + k) for k in range(4))))
    return smallest


def strata_json(args, *command):
    r = nl.strata(args, *command)
    return json.loads(r.stdout) if r is not None else None


def check_lagrange_blocks(args, work):
    cases = [  # (type, degrees, cells per axis, HigherOrderDegrees written, levels)
        (69, (2, 2, 0), 2, False, (1, 2)), (69, (3, 3, 0), 2, False, (1,)), (70, (2, 2, 0), 2, False, (1, 2)),
        (70, (3, 1, 0), 2, True, (1,)), (71, (2, 2, 2), 2, False, (1, 2)), (71, (3, 3, 3), 1, False, (1,)),
        (72, (2, 2, 2), 2, False, (1, 2)), (72, (2, 3, 1), 2, True, (1,)), (73, (2, 2, 2), 2, False, (1, 2)),
        (73, (3, 3, 1), 1, True, (1,))]
    for vtk_type, d, n, with_degrees, levels in cases:
        cells = block_cells(vtk_type, d, n)
        grid = make_grid(vtk_type, cells, cylinder, d if with_degrees else None)
        path = os.path.join(work, f"lagrange{vtk_type}_{''.join(map(str, d))}.vtu")
        nl.write_vtu(grid, path)
        two_d = vtk_type in (69, 70)
        linear = sub_cells(vtk_type, d) * len(cells)
        # (the bend turns some of the tets' sub-tets inside out, VTK's as ours: the same tets)
        smallest = vtk_min_volume(grid) if vtk_type == 71 else None
        nl.check(args, path, grid, linear, 0.01, two_d, expected_points=grid.GetNumberOfPoints(),
                 vtk_min_volume=smallest)
        if 2 in levels:
            nl.check(args, path, grid, linear * (4 if two_d else 8), 0.01, two_d, level=2)
    # Curves: the lattice's lines on the nodes, a quarter circle's length.
    grid = make_grid(68, block_cells(68, (4, 0, 0), 3), lambda p: (math.cos(p[0] * math.pi / 2),
                                                                   math.sin(p[0] * math.pi / 2), 0))
    path = os.path.join(work, "lagrange68.vtu")
    nl.write_vtu(grid, path)
    for level, lines in ((1, 12), (2, 24), (3, 48)):
        info = strata_json(args, "info", "--json", "--subdivision", str(level), path)
        if info is not None and info["cells"] != lines:
            nl.FAILURES.append(f"{path} level {level}: {info['cells']} lines, expected {lines}")


def check_sphere_patch(args, work):
    """Lagrange hexahedra of orders 2 and 3 on the spherical shell patch: VTK and analytic."""
    for order in (2, 3):
        cells = block_cells(72, (order,) * 3, 4)
        cells = [c for c in cells if c[0][2] < 0.25]  # one layer: 4 x 4 x 1 cells through the shell
        cells = [[(p[0], p[1], p[2] * 4) for p in c] for c in cells]
        grid = make_grid(72, cells, sphere_patch)
        path = os.path.join(work, f"sphere{order}.vtu")
        nl.write_vtu(grid, path)
        legacy = os.path.join(work, f"sphere{order}.vtk")
        writer = vtk.vtkUnstructuredGridWriter()
        writer.SetFileName(legacy)
        writer.SetInputData(grid)
        writer.Write()
        for level in (1, 2):
            expected = len(cells) * order ** 3 * 8 ** (level - 1)
            for file in (path, legacy) if level == 1 else (path,):
                nl.check(args, file, grid, expected, 0.01, contoured="radius", level=level,
                         expected_points=grid.GetNumberOfPoints() if level == 1 else None)
            b = strata_json(args, "boundary", "--json", "--subdivision", str(level), path)
            c = strata_json(args, "contour", "--json", "--field", "radius", "--values", "1.5", "--subdivision",
                            str(level), path)
            if b is not None and c is not None:
                ok = nl.close(f"sphere{order} level {level} boundary area (analytic)", b["area"], SPHERE_BOUNDARY, 0.01)
                ok &= nl.close(f"sphere{order} level {level} contour area (analytic)", c["area"], SPHERE_CONTOUR, 0.01)
                print(f"sphere{order}.vtu level {level}: boundary {b['area']:.6g} (analytic {SPHERE_BOUNDARY:.6g}), "
                      f"r = 1.5 {c['area']:.6g} (analytic {SPHERE_CONTOUR:.6g})" + (" ok" if ok else " FAIL"))


def check_type33(args, work):
    cell = vtk.vtkBiQuadraticQuadraticHexahedron()
    pc = cell.GetParametricCoords()
    params = [tuple(pc[3 * i:3 * i + 3]) for i in range(24)]
    cells = block_cells(33, None, 2, params)
    grid = make_grid(33, cells, cylinder)
    path = os.path.join(work, "type33.vtu")
    nl.write_vtu(grid, path)
    for level in (1, 2, 3):
        nl.check(args, path, grid, 8 ** level * len(cells), 0.01, level=level)


def check_levels(args, work):
    """The quadratic tet block at every level: 8^L tets a cell, VTK's boundary at L = 1..3,
    and the time each level takes (each level's tets, eight times the last's)."""
    cells = nl.lattice_cells(24)
    grid = nl.make_grid(cells, True)
    path = os.path.join(work, "tetra10_levels.vtu")
    nl.write_vtu(grid, path)
    times = []
    for level in range(0, 5):
        start = time.perf_counter()
        info = strata_json(args, "info", "--json", "--subdivision", str(level), path)
        times.append(time.perf_counter() - start)
        expected = len(cells) * 8 ** level
        if info is not None and info["cells"] != expected:
            nl.FAILURES.append(f"{path} level {level}: {info['cells']} cells, expected {expected}")
        if level in (2, 3):
            nl.check(args, path, grid, expected, 0.01, level=level)
    print("tetra10 block, strata info at levels 0-4: " + ", ".join(f"{t * 1000:.0f} ms" for t in times) +
          f" ({len(cells)} cells: {len(cells) * 8 ** 4} tets at level 4)")
    # Two pieces of HEX20 at level 2: the wall between them must weld (else it is boundary).
    hex20 = nl.make_grid(nl.lattice_cells(25), True)
    cells = nl.lattice_cells(25)
    half = len(cells) // 2
    for k, part in enumerate((cells[:half], cells[half:])):
        nl.write_vtu(nl.make_grid(part, True, first_cell=k * half), os.path.join(work, f"hex20_{k}.vtu"))
    with open(os.path.join(work, "hex20.pvtu"), "w") as f:
        f.write(nl.PVTU)
    nl.check(args, os.path.join(work, "hex20.pvtu"), hex20, 64 * len(cells), 0.01, level=2)


BAD_VTU = """<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="2.2" byte_order="LittleEndian">
<UnstructuredGrid><Piece NumberOfPoints="{n}" NumberOfCells="1">
<CellData>{cell_data}</CellData>
<Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">{xyz}</DataArray></Points>
<Cells><DataArray type="Int64" Name="connectivity" format="ascii">{ids}</DataArray>
<DataArray type="Int64" Name="offsets" format="ascii">{n}</DataArray>
<DataArray type="UInt8" Name="types" format="ascii">{type}</DataArray></Cells>
</Piece></UnstructuredGrid></VTKFile>
"""


def check_malformed(args, work):
    def vtu(name, vtk_type, n, cell_data=""):
        path = os.path.join(work, name)
        with open(path, "w") as f:
            f.write(BAD_VTU.format(n=n, type=vtk_type, cell_data=cell_data, ids=" ".join(map(str, range(n))),
                                   xyz=" ".join(f"{i} {i % 3} {i % 5}" for i in range(n))))
        return path
    degrees = ('<DataArray type="Int32" Name="HigherOrderDegrees" NumberOfComponents="3" format="ascii">'
               '2 2 1</DataArray>')
    cases = [(vtu("hex26.vtu", 72, 26), "cell 0 (Lagrange hexahedron): it has 26 points, which no order gives"),
             (vtu("quad_degrees.vtu", 70, 8, degrees), "cell 0 (Lagrange quadrilateral): it has 8 points, but its "
                                                       "HigherOrderDegrees (2, 2, 1)"),
             (vtu("pyramid.vtu", 74, 14), "cell 0 has unknown or unsupported cell type 74")]
    # The same bad hexahedron in a legacy file VTK writes.
    grid = vtk.vtkUnstructuredGrid()
    points = vtk.vtkPoints()
    for i in range(26):
        points.InsertNextPoint(i, i % 3, i % 5)
    grid.SetPoints(points)
    grid.InsertNextCell(72, 26, list(range(26)))
    legacy = os.path.join(work, "hex26.vtk")
    writer = vtk.vtkUnstructuredGridWriter()
    writer.SetFileName(legacy)
    writer.SetInputData(grid)
    writer.Write()
    cases.append((legacy, "cell 0 (Lagrange hexahedron): it has 26 points, which no order gives"))
    for path, needle in cases:
        nl.expect_exit_2(args, path, needle)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--strata", required=True)
    parser.add_argument("--workdir")
    parser.add_argument("--part", choices=("blocks", "sphere", "levels"), help="one part (default: all)")
    args = parser.parse_args()
    parts = {"blocks": (check_lagrange_blocks,), "sphere": (check_sphere_patch,),
             "levels": (check_type33, check_levels, check_malformed)}
    with tempfile.TemporaryDirectory() as tmp:
        work = args.workdir or tmp
        os.makedirs(work, exist_ok=True)
        for part, checks in parts.items():
            if args.part in (None, part):
                for run in checks:
                    run(args, work)
    if nl.FAILURES:
        sys.exit("FAIL:\n  " + "\n  ".join(nl.FAILURES))
    print(f"lagrange interop: ok ({len(nl.DEVIATIONS)} comparisons, largest deviation {max(nl.DEVIATIONS):.3%})")


if __name__ == "__main__":
    main()
