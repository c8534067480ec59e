#!/usr/bin/python3
"""strata's tessellation of nonlinear and polyhedral cells against VTK's on the same files.

Makes its own grids with VTK: for each quadratic type a small block of cells (straight, and
curved: every node, mid-edge ones included, bent onto a cylindrical shell), 5- and 6-sided
prism columns, a hexahedral box written as polyhedra (type 42), the HEX20 grid as a legacy
.vtk and as a two-piece .pvtu, and Exodus HEX20, HEX27 and TETRA10 files (the Exodus
library, as exodus_interop.py writes them). For each it checks `strata info --json` (cells:
each cell's split count; fields and their ranges), `strata quality` (every sub-cell's volume
positive), `strata boundary` against vtkDataSetSurfaceFilter at nonlinear subdivision level
1 + vtkTriangleFilter + vtkMassProperties (lengths for 2D cells) and `strata contour` (3D
cells) against vtkContourFilter, within 1 % for curved cells and 0.5 % for straight ones.
Malformed files (an open polyhedron, a point id past the points, a wrong node count) must
exit 2 naming the file.
Usage: nonlinear_interop.py --strata PATH [--workdir DIR] [--no-exodus]
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

import vtk

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from exodus_interop import ExodusWriter  # noqa: E402

# Linear cells each type becomes at level 1 (mesh/nonlinear_cells.hpp).
SPLIT = {21: 2, 22: 4, 23: 4, 24: 8, 25: 8, 26: 8, 27: 10, 28: 4, 29: 8, 15: 5, 16: 6, 42: 6}
CLASSES = {21: "vtkQuadraticEdge", 22: "vtkQuadraticTriangle", 23: "vtkQuadraticQuad", 24: "vtkQuadraticTetra",
           25: "vtkQuadraticHexahedron", 26: "vtkQuadraticWedge", 28: "vtkBiQuadraticQuad",
           29: "vtkTriQuadraticHexahedron"}
N = 2  # cells of the block per axis
FAILURES = []
DEVIATIONS = []  # |strata / VTK - 1| of each comparison that passed


def params(vtk_type):
    cell = getattr(vtk, CLASSES[vtk_type])()
    p = cell.GetParametricCoords()
    return [(p[3 * i], p[3 * i + 1], p[3 * i + 2]) for i in range(cell.GetNumberOfPoints())]


def at(origin, axes, r):
    """origin + sum r[k] * axes[k] (lattice coordinates, in quarters of a block cell)."""
    return tuple(round(origin[d] + sum(r[k] * axes[k][d] for k in range(len(axes)))) for d in range(3))


def lattice_cells(vtk_type):
    """The block's cells as (type, [lattice point per node]): a cell's nodes from VTK's own
    parametric coordinates, so the node order is VTK's by construction."""
    cells = []
    two_d = vtk_type in (22, 23, 28)
    for a in range(N):
        for b in range(N):
            for c in range(1 if two_d else N):
                o = (4 * a, 4 * b, 4 * c)
                x, y, z = (4, 0, 0), (0, 4, 0), (0, 0, 4)
                if vtk_type in (23, 25, 28, 29):
                    cells.append((vtk_type, [at(o, (x, y, z), p) for p in params(vtk_type)]))
                elif vtk_type in (22, 26):  # two per square, the second turned half round (r, s swapped: positive)
                    far = at(o, (x, y), (1, 1))
                    for origin, sign in ((o, 1), (far, -1)):
                        ax = tuple(sign * v for v in y), tuple(sign * v for v in x), z
                        cells.append((vtk_type, [at(origin, ax, p) for p in params(vtk_type)]))
                elif vtk_type == 24:  # six Kuhn tets per cube, conforming across cubes
                    for order in ((0, 1, 2), (0, 2, 1), (1, 0, 2), (1, 2, 0), (2, 0, 1), (2, 1, 0)):
                        v = [o]
                        for k in order:
                            v.append(tuple(v[-1][d] + (4 if d == k else 0) for d in range(3)))
                        e = [tuple(v[i][d] - v[0][d] for d in range(3)) for i in (1, 2, 3)]
                        det = (e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) - e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0])
                               + e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]))
                        if det < 0:
                            v[1], v[2] = v[2], v[1]
                        edges = ((0, 1), (1, 2), (2, 0), (0, 3), (1, 3), (2, 3))
                        nodes = v + [tuple((v[i][d] + v[j][d]) // 2 for d in range(3)) for i, j in edges]
                        cells.append((24, nodes))
                elif vtk_type == 27:  # six pyramids from each cube's faces to its centre
                    corner = [at(o, (x, y, z), p) for p in params(25)[:8]]
                    apex = at(o, (x, y, z), (0.5, 0.5, 0.5))
                    for face in ((0, 1, 2, 3), (4, 7, 6, 5), (0, 4, 5, 1), (1, 5, 6, 2), (2, 6, 7, 3), (3, 7, 4, 0)):
                        base = [corner[i] for i in face]
                        mid = [tuple((base[i][d] + base[(i + 1) % 4][d]) // 2 for d in range(3)) for i in range(4)]
                        up = [tuple((base[i][d] + apex[d]) // 2 for d in range(3)) for i in range(4)]
                        cells.append((27, base + [apex] + mid + up))
    return cells


def polyhedron_cells():
    """The hexahedral block as polyhedra: (42, lattice points, faces as indices into them)."""
    out = []
    for a in range(N):
        for b in range(N):
            for c in range(N):
                o = (4 * a, 4 * b, 4 * c)
                corner = [at(o, ((4, 0, 0), (0, 4, 0), (0, 0, 4)), p) for p in params(25)[:8]]
                faces = ((0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7))
                out.append((42, corner, faces))
    return out


def bend(p, curved):
    """Lattice point -> world: the unit block, or bent a quarter round a cylinder (radius 1 to 2,
    orientation kept)."""
    x, y, z = (v / (4.0 * N) for v in p)
    if not curved:
        return (x, y, z)
    theta, radius = y * math.pi / 2, 1 + x
    return (radius * math.cos(theta), radius * math.sin(theta), z)


def make_grid(cells, curved, float_points=None, first_cell=0):
    grid, points, index = vtk.vtkUnstructuredGrid(), vtk.vtkPoints(), {}
    points.SetDataTypeToDouble()
    straight = []

    def point(p):
        if p not in index:
            index[p] = points.InsertNextPoint(bend(p, curved) if float_points is None else p)
            straight.append(bend(p, False) if float_points is None else p)
        return index[p]

    for cell in cells:
        ids = [point(p) for p in cell[1]]
        if cell[0] == 42:
            stream = [len(cell[2])]
            for f in cell[2]:
                stream += [len(f)] + [ids[i] for i in f]
            id_list = vtk.vtkIdList()
            for v in stream:
                id_list.InsertNextId(v)
            grid.InsertNextCell(42, id_list)
        else:
            grid.InsertNextCell(cell[0], len(ids), ids)
    grid.SetPoints(points)
    # Fields: one linear in the straight positions (interpolates within its range), and the
    # distance from a point off the block's corner, what is contoured.
    linear, distance, number = vtk.vtkDoubleArray(), vtk.vtkDoubleArray(), vtk.vtkIntArray()
    linear.SetName("linear")
    distance.SetName("distance")
    number.SetName("cell_number")
    for i, s in enumerate(straight):
        linear.InsertNextValue(1 + s[0] + 2 * s[1] - s[2])
        q = points.GetPoint(i)
        distance.InsertNextValue(math.dist(q, (-0.3, -0.2, -0.1)))
    for c in range(grid.GetNumberOfCells()):
        number.InsertNextValue(first_cell + c)
    grid.GetPointData().AddArray(linear)
    grid.GetPointData().AddArray(distance)
    grid.GetCellData().AddArray(number)
    return grid


def prism_cells(sides):
    """A column of three prisms of `sides` sides (radius 1, counter-clockwise from the top)."""
    ring = [(math.cos(2 * math.pi * k / sides), math.sin(2 * math.pi * k / sides)) for k in range(sides)]
    return [(14 + sides - 4, [(x, y, float(z)) for z in (layer, layer + 1) for (x, y) in ring]) for layer in range(3)]


def write_vtu(grid, path):
    w = vtk.vtkXMLUnstructuredGridWriter()
    w.SetFileName(path)
    w.SetInputData(grid)
    assert w.Write() == 1, path


def strata(args, *command, expect=0):
    r = subprocess.run([args.strata, *command], capture_output=True, text=True, timeout=300)
    if r.returncode != expect:
        FAILURES.append(f"strata {' '.join(command)} exited {r.returncode} (expected {expect}): {r.stderr.strip()}")
        return None
    return r


def vtk_measure(grid, two_d, level=1):
    """VTK's boundary at nonlinear subdivision `level`: area (3D cells) or length (2D cells)."""
    surface = vtk.vtkDataSetSurfaceFilter()
    surface.SetInputData(grid)
    surface.SetNonlinearSubdivisionLevel(level)
    if two_d:
        edges = vtk.vtkFeatureEdges()
        edges.SetInputConnection(surface.GetOutputPort())
        for flag in ("FeatureEdges", "NonManifoldEdges", "ManifoldEdges"):
            getattr(edges, flag + "Off")()
        edges.BoundaryEdgesOn()
        edges.Update()
        out = edges.GetOutput()
        return sum(math.dist(out.GetPoint(out.GetCell(c).GetPointId(0)), out.GetPoint(out.GetCell(c).GetPointId(1)))
                   for c in range(out.GetNumberOfCells()))
    return triangle_area(surface)


def triangle_area(algorithm):
    triangles = vtk.vtkTriangleFilter()
    triangles.SetInputConnection(algorithm.GetOutputPort())
    mass = vtk.vtkMassProperties()
    mass.SetInputConnection(triangles.GetOutputPort())
    mass.Update()
    return mass.GetSurfaceArea()


def vtk_contour(grid, field, value):
    contour = vtk.vtkContourFilter()
    contour.SetInputData(grid)
    contour.SetInputArrayToProcess(0, 0, 0, vtk.vtkDataObject.FIELD_ASSOCIATION_POINTS, field)
    contour.SetValue(0, value)
    contour.Update()
    return triangle_area(contour)


def close(what, ours, theirs, tolerance):
    if theirs == 0 or abs(ours / theirs - 1) > tolerance:
        FAILURES.append(f"{what}: strata {ours:.8g}, VTK {theirs:.8g} (tolerance {tolerance:.1%})")
        return False
    DEVIATIONS.append(abs(ours / theirs - 1))
    return True


def check(args, path, grid, expected_cells, tolerance, two_d=False, reference=None, contoured="distance",
          contour_grid=None, level=1, expected_points=None, vtk_min_volume=None):
    """Compares strata on `path` with VTK on `grid` (the same cells; `reference` for .vtk/.e
    files that VTK reads itself) at subdivision `level` (contours at level 1 only: VTK's
    contour filter does not subdivide). Every sub-cell's volume must be positive, or equal
    `vtk_min_volume` at the least (the smallest of VTK's own linear sub-cells, where the
    cells' curvature turns some inside out)."""
    name = os.path.basename(path) + ("" if level == 1 else f" (level {level})")
    path_args = [path] if level == 1 else ["--subdivision", str(level), path]
    r = strata(args, "info", "--json", *path_args)
    if r is None:
        return
    info = json.loads(r.stdout)
    if info["cells"] != expected_cells:
        FAILURES.append(f"{name}: {info['cells']} cells, expected {expected_cells}")
    if expected_points is not None and info["points"] != expected_points:
        FAILURES.append(f"{name}: {info['points']} points, expected {expected_points}")
    if "tessellated into" not in r.stderr:
        FAILURES.append(f"{name}: no tessellation warning: {r.stderr!r}")
    fields = {f["name"]: f for f in info["fields"]}
    data = (reference or grid).GetPointData()
    for field in ("linear", "distance"):
        if field not in fields:
            FAILURES.append(f"{name}: no field {field}: {sorted(fields)}")
            continue
        theirs = data.GetArray(field).GetRange()
        ours = fields[field]["range"]
        if field == "linear" and any(abs(a - b) > 1e-6 for a, b in zip(ours, theirs)):
            FAILURES.append(f"{name}: range of {field}: strata {ours}, VTK {theirs}")
    if "cell_number" in fields and fields["cell_number"]["range"] != [0, grid.GetNumberOfCells() - 1]:
        FAILURES.append(f"{name}: cell_number range {fields['cell_number']['range']}")
    if not two_d:  # every sub-cell in VTK's orientation
        q = strata(args, "quality", "--json", "--metric", "volume", *path_args)
        smallest = json.loads(q.stdout)["metrics"][0]["min"] if q is not None else 1
        if vtk_min_volume is not None and abs(smallest - vtk_min_volume) > 1e-9 + 1e-3 * abs(vtk_min_volume):
            FAILURES.append(f"{name}: the smallest sub-cell's volume is {smallest}, VTK's {vtk_min_volume}")
        elif vtk_min_volume is None and smallest <= 0:
            FAILURES.append(f"{name}: a cell of volume {smallest} <= 0")
    b = strata(args, "boundary", "--json", *path_args)
    c_value = sum(data.GetArray(contoured).GetRange()) / 2
    c = strata(args, "contour", "--json", "--field", contoured, "--values", str(c_value), *path_args)
    if b is None or c is None:
        return
    key = "length" if two_d else "area"
    ok = close(f"{name} boundary {key}", json.loads(b.stdout)[key], vtk_measure(grid, two_d, level), tolerance)
    if not two_d and level == 1:  # (strata's contour makes isosurfaces of 3D cells only)
        ok &= close(f"{name} contour area", json.loads(c.stdout)["area"], vtk_contour(contour_grid or grid, contoured, c_value),
                    tolerance)
    print(f"{name}: {info['cells']} cells, {info['points']} points, boundary {key} "
          f"{json.loads(b.stdout)[key]:.6g}" + (" ok" if ok else " FAIL"))


def exodus_file(path, grid, type_name, vtk_to_exodus):
    """`grid`'s cells (one VTK type) as one Exodus block, nodes in Exodus' order."""
    xyz = []
    for i in range(grid.GetNumberOfPoints()):
        xyz += list(grid.GetPoint(i))
    conn = []
    for c in range(grid.GetNumberOfCells()):
        ids = [grid.GetCell(c).GetPointId(k) for k in range(grid.GetCell(c).GetNumberOfPoints())]
        exodus_ids = [0] * len(ids)
        for k, e in enumerate(vtk_to_exodus):
            exodus_ids[e] = ids[k] + 1
        conn += exodus_ids
    w = ExodusWriter(path, 3, xyz, [(1, type_name, len(vtk_to_exodus), conn)])
    w.lib.ex_close(w.id)


def vtk_exodus(path):
    r = vtk.vtkExodusIIReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput().GetBlock(0).GetBlock(0)


PVTU = """<?xml version="1.0"?>
<VTKFile type="PUnstructuredGrid" version="0.1" byte_order="LittleEndian">
<PUnstructuredGrid GhostLevel="0">
<PPointData><PDataArray type="Float64" Name="linear"/><PDataArray type="Float64" Name="distance"/></PPointData>
<PCellData><PDataArray type="Int32" Name="cell_number"/></PCellData>
<PPoints><PDataArray type="Float64" Name="Points" NumberOfComponents="3"/></PPoints>
<Piece Source="hex20_0.vtu"/><Piece Source="hex20_1.vtu"/>
</PUnstructuredGrid></VTKFile>
"""

MALFORMED_VTU = """<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian">
<UnstructuredGrid><Piece NumberOfPoints="10" NumberOfCells="1">
<Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">
0 0 0 1 0 0 0 1 0 0 0 1 .5 0 0 .5 .5 0 0 .5 0 0 0 .5 .5 0 .5 0 .5 .5</DataArray></Points>
<Cells><DataArray type="Int64" Name="connectivity" format="ascii">{ids}</DataArray>
<DataArray type="Int64" Name="offsets" format="ascii">{end}</DataArray>
<DataArray type="UInt8" Name="types" format="ascii">24</DataArray></Cells>
</Piece></UnstructuredGrid></VTKFile>
"""


def check_malformed(args, work):
    cases = {"missing_node.vtu": MALFORMED_VTU.format(ids="0 1 2 3 4 5 6 7 8 12", end=10),
             "node_count.vtu": MALFORMED_VTU.format(ids="0 1 2 3 4 5 6 7 8", end=9)}
    for name, text in cases.items():
        with open(os.path.join(work, name), "w") as f:
            f.write(text)
    # An open polyhedron: the box's first cell without its top face.
    _, corners, faces = polyhedron_cells()[0]
    open_grid = make_grid([(42, corners, faces[:1] + faces[2:])], False)
    write_vtu(open_grid, os.path.join(work, "open_polyhedron.vtu"))
    expect = {"missing_node.vtu": "point id 12", "node_count.vtu": "has 9 point ids",
              "open_polyhedron.vtu": "not closed"}
    for name, needle in expect.items():
        expect_exit_2(args, os.path.join(work, name), "cell 0", needle)


def expect_exit_2(args, path, *needles):
    """`strata info path` must exit 2, naming the file and saying each of `needles`."""
    name = os.path.basename(path)
    r = strata(args, "info", path, expect=2)
    if r is not None and not all(n in r.stderr for n in (name, *needles)):
        FAILURES.append(f"{name}: the error does not name the file and say {needles}: {r.stderr.strip()}")
    elif r is not None:
        print(f"{name}: exit 2: {r.stderr.strip()}")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--strata", required=True)
    parser.add_argument("--workdir")
    parser.add_argument("--no-exodus", action="store_true", help="strata was built without Exodus support")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        work = args.workdir or tmp
        os.makedirs(work, exist_ok=True)
        for vtk_type in (24, 25, 22, 23, 26, 29, 28, 27):
            two_d = vtk_type in (22, 23, 28)
            for curved in (False, True):
                cells = lattice_cells(vtk_type)
                grid = make_grid(cells, curved)
                path = os.path.join(work, f"type{vtk_type}_{'curved' if curved else 'straight'}.vtu")
                write_vtu(grid, path)
                check(args, path, grid, SPLIT[vtk_type] * len(cells), 0.01 if curved else 0.005, two_d)
        for sides in (5, 6):
            cells = prism_cells(sides)
            grid = make_grid(cells, False, float_points=True)
            path = os.path.join(work, f"prisms{sides}.vtu")
            write_vtu(grid, path)
            check(args, path, grid, sides * len(cells), 0.005)
        box = polyhedron_cells()
        grid = make_grid(box, False)
        path = os.path.join(work, "polyhedra.vtu")
        write_vtu(grid, path)
        # Contoured: a linear field (a polyhedron has no interpolation of its own; every
        # decomposition contours a linear field exactly), against VTK on the same box as
        # hexahedra: VTK 9.1's vtkPolyhedron::Contour misses part of the plane (1.07 of 1.22).
        hexahedra = make_grid([(12, corners) for (_, corners, _) in box], False)
        check(args, path, grid, 6 * len(box), 0.005, contoured="linear", contour_grid=hexahedra)

        # The curved HEX20 block as a legacy .vtk and as a .pvtu of two pieces.
        hex20 = make_grid(lattice_cells(25), True)
        legacy = os.path.join(work, "hex20.vtk")
        writer = vtk.vtkUnstructuredGridWriter()
        writer.SetFileName(legacy)
        writer.SetInputData(hex20)
        writer.Write()
        check(args, legacy, hex20, 8 * hex20.GetNumberOfCells(), 0.01)
        # (two pieces of half the cells each, sharing the points of their wall)
        cells = lattice_cells(25)
        half = len(cells) // 2
        for k, part in enumerate((cells[:half], cells[half:])):
            write_vtu(make_grid(part, True, first_cell=k * half), os.path.join(work, f"hex20_{k}.vtu"))
        with open(os.path.join(work, "hex20.pvtu"), "w") as f:
            f.write(PVTU)
        check(args, os.path.join(work, "hex20.pvtu"), hex20, 8 * hex20.GetNumberOfCells(), 0.01)

        # Exodus HEX20, HEX27 and TETRA10 blocks, curved, read by VTK's own Exodus reader too.
        hex20_order = list(range(12)) + [16, 17, 18, 19, 12, 13, 14, 15]  # VTK node k = Exodus node order[k]
        # HEX27: Exodus' centre (node 21) and face centres (bottom, top, -x, +x, -y, +y) come
        # before VTK's order of them (-x, +x, -y, +y, bottom, top, centre).
        hex27_order = hex20_order + [23, 24, 25, 26, 21, 22, 20]
        exodus_types = (("HEX20", 25, hex20_order), ("HEX27", 29, hex27_order), ("TETRA10", 24, list(range(10))))
        for type_name, vtk_type, order in () if args.no_exodus else exodus_types:
            grid = make_grid(lattice_cells(vtk_type), True)
            path = os.path.join(work, f"{type_name.lower()}.e")
            exodus_file(path, grid, type_name, order)
            theirs = vtk_exodus(path)
            if theirs.GetNumberOfCells() != grid.GetNumberOfCells() or theirs.GetCellType(0) != vtk_type:
                FAILURES.append(f"{path}: VTK reads {theirs.GetNumberOfCells()} cells of type {theirs.GetCellType(0)}")
            r = strata(args, "info", "--json", path)
            if r is not None:
                if json.loads(r.stdout)["cells"] != 8 * grid.GetNumberOfCells():
                    FAILURES.append(f"{path}: {json.loads(r.stdout)['cells']} cells")
                for level in (1, 2):  # (level 2: the Exodus nodes reordered, then halved again)
                    b = strata(args, "boundary", "--json", "--subdivision", str(level), path)
                    if b is not None and close(f"{type_name} boundary area at level {level}",
                                               json.loads(b.stdout)["area"], vtk_measure(theirs, False, level), 0.01):
                        print(f"{os.path.basename(path)}: boundary area {json.loads(b.stdout)['area']:.6g} "
                              f"at level {level} ok")
        check_malformed(args, work)
    if FAILURES:
        sys.exit("FAIL:\n  " + "\n  ".join(FAILURES))
    print(f"nonlinear interop: ok ({len(DEVIATIONS)} comparisons, largest deviation {max(DEVIATIONS):.3%})")


if __name__ == "__main__":
    main()
