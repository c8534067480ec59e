#!/usr/bin/python3
"""strata's Exodus II reader against VTK's vtkExodusIIReader on the same files.

Writes Exodus files with Sandia's Exodus library itself (through ctypes, the library strata
reads with): a hybrid volume (a layer of hexahedra under a layer of wedges in three blocks, and
a separate block of tetrahedra), a planar quad mesh with a 2-component nodal vector, a HEX20
block (read at --subdivision 0, as its corners), and nodal, element and global variables over two time steps. For each file it checks
that `strata info --json` reports VTK's cell and point counts and the field names and ranges of
the first time step (vectors by magnitude), and that `strata boundary --json` finds the area of
VTK's surface (vtkDataSetSurfaceFilter of the blocks merged) within 0.5 %, and that after
`strata convert x.e x.vtu` VTK's vtkCellSizeFilter finds every cell's signed volume positive
(strata reorders Exodus' wedges to VTK's; VTK's own Exodus reader does not, and its wedges come
out inside out).
Usage: exodus_interop.py --strata PATH [--keep DIR]
"""
import argparse
import ctypes
import json
import math
import os
import subprocess
import sys
import tempfile

import vtk
from vtk.util.numpy_support import vtk_to_numpy

EX_CLOBBER = 0x0008
EX_NODE_SET, EX_SIDE_SET = 2, 3  # ex_entity_type
EX_API_VERS_NODOT = 602  # exodusII.h of libexodusii-dev 6.02
TOLERANCE = 0.005


class ExodusWriter:
    """The few calls of the Exodus C API that a writer needs (ints 32-bit, reals double)."""

    def __init__(self, path, dimension, coordinates, blocks, node_sets=(), side_sets=()):
        """node_sets: (id, name, [node]); side_sets: (id, name, [element], [side]); 1-based, names may be empty."""
        self.lib = ctypes.CDLL("libexoIIv2c.so")
        self.lib.ex_opts(0)
        cpu, io = ctypes.c_int(8), ctypes.c_int(8)
        self.id = self.lib.ex_create_int(path.encode(), EX_CLOBBER, ctypes.byref(cpu), ctypes.byref(io),
                                         EX_API_VERS_NODOT)
        assert self.id >= 0, path
        self.nodes = len(coordinates) // dimension
        self.blocks = blocks
        elements = sum(len(conn) // n for (_, _, n, conn) in blocks)
        self.check(self.lib.ex_put_init(self.id, b"strata interop", ctypes.c_int64(dimension),
                                        ctypes.c_int64(self.nodes), ctypes.c_int64(elements),
                                        ctypes.c_int64(len(blocks)), ctypes.c_int64(len(node_sets)),
                                        ctypes.c_int64(len(side_sets))))
        axes = [self.doubles([coordinates[i * dimension + d] for i in range(self.nodes)]) for d in range(dimension)]
        while len(axes) < 3:
            axes.append(None)
        self.check(self.lib.ex_put_coord(self.id, *axes))
        for (block_id, type_name, nodes_per, conn) in blocks:
            self.check(self.lib.ex_put_elem_block(self.id, ctypes.c_int64(block_id), type_name.encode(),
                                                  ctypes.c_int64(len(conn) // nodes_per), ctypes.c_int64(nodes_per),
                                                  ctypes.c_int64(0)))
            self.check(self.lib.ex_put_elem_conn(self.id, ctypes.c_int64(block_id), (ctypes.c_int * len(conn))(*conn)))
        for kind, sets in ((EX_NODE_SET, node_sets), (EX_SIDE_SET, side_sets)):
            for (set_id, _, entries, *extra) in sets:
                self.check(self.lib.ex_put_set_param(self.id, kind, ctypes.c_int64(set_id), ctypes.c_int64(len(entries)),
                                                     ctypes.c_int64(0)))
                extra_list = (ctypes.c_int * len(extra[0]))(*extra[0]) if extra else None
                self.check(self.lib.ex_put_set(self.id, kind, ctypes.c_int64(set_id),
                                               (ctypes.c_int * len(entries))(*entries), extra_list))
            if sets:
                names = (ctypes.c_char_p * len(sets))(*[name.encode() for (_, name, *_) in sets])
                self.check(self.lib.ex_put_names(self.id, kind, names))

    @staticmethod
    def doubles(values):
        return (ctypes.c_double * len(values))(*values)

    @staticmethod
    def check(status):
        assert status >= 0, status

    def names(self, kind, names):
        if names:
            self.check(self.lib.ex_put_var_param(self.id, kind.encode(), len(names)))
            array = (ctypes.c_char_p * len(names))(*[n.encode() for n in names])
            self.check(self.lib.ex_put_var_names(self.id, kind.encode(), len(names), array))

    def variables(self, nodal, element, glob):
        self.nodal, self.element, self.glob = nodal, element, glob
        self.names("n", nodal)
        self.names("e", element)
        self.names("g", glob)

    def step(self, step, time, nodal_values, element_values, global_values):
        """nodal_values[v] has one value per node; element_values[v][b] one per element of block b."""
        self.check(self.lib.ex_put_time(self.id, step, ctypes.byref(ctypes.c_double(time))))
        for v, values in enumerate(nodal_values):
            self.check(self.lib.ex_put_nodal_var(self.id, step, v + 1, ctypes.c_int64(self.nodes), self.doubles(values)))
        for v, per_block in enumerate(element_values):
            for (block_id, _, _, _), values in zip(self.blocks, per_block):
                self.check(self.lib.ex_put_elem_var(self.id, step, v + 1, ctypes.c_int64(block_id),
                                                    ctypes.c_int64(len(values)), self.doubles(values)))
        if global_values:
            self.check(self.lib.ex_put_glob_vars(self.id, step, len(global_values), self.doubles(global_values)))

    def close(self):
        self.lib.ex_close(self.id)


def grid_nodes(nx, ny, nz):
    """Nodes of an nx x ny x nz lattice (unit spacing, slightly sheared so no face is axis-aligned by chance)."""
    xyz = []
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                xyz += [i + 0.1 * k, j, 0.8 * k]
    return xyz


def hybrid_file(path):
    # Hexahedra in z layer 0, each hex of layer 1 as two wedges (Exodus order: the first
    # triangle counter-clockwise seen from the second), a disjoint block of Kuhn tetrahedra.
    nx, ny, nz = 4, 3, 3
    node = lambda i, j, k: 1 + i + nx * (j + ny * k)
    hexes, wedges = [], []
    for j in range(ny - 1):
        for i in range(nx - 1):
            c = [node(i, j, 0), node(i + 1, j, 0), node(i + 1, j + 1, 0), node(i, j + 1, 0),
                 node(i, j, 1), node(i + 1, j, 1), node(i + 1, j + 1, 1), node(i, j + 1, 1)]
            hexes += c
            a = [node(i, j, 1), node(i + 1, j, 1), node(i, j + 1, 1), node(i, j, 2), node(i + 1, j, 2), node(i, j + 1, 2)]
            b = [node(i + 1, j, 1), node(i + 1, j + 1, 1), node(i, j + 1, 1),
                 node(i + 1, j, 2), node(i + 1, j + 1, 2), node(i, j + 1, 2)]
            wedges += a + b
    xyz = grid_nodes(nx, ny, nz)
    base = len(xyz) // 3
    cube = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
    for (x, y, z) in cube:
        xyz += [x + 10, y, z]
    tets = []
    for t in [(0, 1, 2, 6), (0, 2, 3, 6), (0, 3, 7, 6), (0, 7, 4, 6), (0, 4, 5, 6), (0, 5, 1, 6)]:
        tets += [base + 1 + v for v in t]
    blocks = [(1, "HEX8", 8, hexes), (2, "WEDGE6", 6, wedges), (5, "TETRA4", 4, tets)]
    w = ExodusWriter(path, 3, xyz, blocks)
    nodes = len(xyz) // 3
    w.variables(["vel_x", "vel_y", "vel_z", "temperature"], ["pressure"], ["energy"])
    for step, time in [(1, 0.0), (2, 0.25)]:
        vel = [[xyz[3 * n + d] * step for n in range(nodes)] for d in range(3)]
        temperature = [math.sin(xyz[3 * n]) + step for n in range(nodes)]
        pressure = [[float(b * 10 + e + step) for e in range(len(conn) // npe)] for b, (_, _, npe, conn) in enumerate(blocks)]
        w.step(step, time, vel + [temperature], [pressure], [42.0 * step])
    w.close()


def quad_lattice(nx, ny):
    """2D nodes (x, y) of an nx x ny lattice, slightly sheared, and its quads (1-based, Exodus order)."""
    xyz = []
    for j in range(ny):
        for i in range(nx):
            xyz += [i * 0.5, j * 0.25 + 0.05 * i]
    quads = []
    for j in range(ny - 1):
        for i in range(nx - 1):
            n = 1 + i + nx * j
            quads += [n, n + 1, n + 1 + nx, n + nx]
    return xyz, quads


def quad_file(path):
    nx, ny = 5, 4
    xyz, quads = quad_lattice(nx, ny)
    w = ExodusWriter(path, 2, xyz, [(3, "QUAD4", 4, quads)])
    nodes = nx * ny
    w.variables(["uX", "uY", "phi"], [], [])
    w.step(1, 1.0, [[xyz[2 * n] for n in range(nodes)], [-xyz[2 * n + 1] for n in range(nodes)],
                    [float(n) for n in range(nodes)]], [], [])
    w.close()


def hex20_file(path):
    # Two HEX20 cells sharing a face, mid-edge nodes at the edges' midpoints (flat faces).
    corners = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
    # Exodus HEX20 edges: 9-12 bottom, 13-16 vertical, 17-20 top.
    edges = [(0, 1), (1, 2), (2, 3), (3, 0), (0, 4), (1, 5), (2, 6), (3, 7), (4, 5), (5, 6), (6, 7), (7, 4)]
    xyz, index, conn = [], {}, []

    def point(p):
        if p not in index:
            index[p] = len(index) + 1
            xyz.extend(p)
        return index[p]

    for dx in (0, 1):
        c = [(x + dx, y, z) for (x, y, z) in corners]
        ids = [point(p) for p in c]
        for (a, b) in edges:
            ids.append(point(tuple((c[a][d] + c[b][d]) / 2 for d in range(3))))
        conn += ids
    w = ExodusWriter(path, 3, xyz, [(9, "HEX20", 20, conn)])
    w.close()


def vtk_read(path):
    r = vtk.vtkExodusIIReader()
    r.SetFileName(path)
    r.UpdateInformation()
    for kind in (vtk.vtkExodusIIReader.NODAL, vtk.vtkExodusIIReader.ELEM_BLOCK, vtk.vtkExodusIIReader.GLOBAL):
        r.SetAllArrayStatus(kind, 1)
    r.Update()
    append = vtk.vtkAppendFilter()
    append.MergePointsOn()
    it = r.GetOutput().NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        append.AddInputData(it.GetCurrentDataObject())
        it.GoToNextItem()
    append.Update()
    return append.GetOutput(), r.GetOutput()


def vtk_fields(grid, multiblock):
    fields = {}
    for association, data in (("point", grid.GetPointData()), ("cell", grid.GetCellData())):
        for a in range(data.GetNumberOfArrays()):
            array = data.GetArray(a)
            name = array.GetName()
            if name in ("ObjectId", "GlobalNodeId", "GlobalElementId", "PedigreeElementId", "PedigreeNodeId"):
                continue
            fields[(name, association)] = array.GetRange(-1 if array.GetNumberOfComponents() > 1 else 0)
    # Global variables: field data of every block (VTK copies them into each).
    block = multiblock.GetBlock(0).GetBlock(0)
    field_data = block.GetFieldData()
    for a in range(field_data.GetNumberOfArrays()):
        array = field_data.GetArray(a)
        if array is None or array.GetName() in ("QA Records", "Info Records", "Time", "TimeValue", "ElementBlockIds") \
                or array.GetNumberOfComponents() != 1 or array.GetDataType() not in (vtk.VTK_DOUBLE, vtk.VTK_FLOAT):
            continue
        values = vtk_to_numpy(array)
        fields[(array.GetName(), "global")] = (float(values[0]), float(values[0]))  # the first step
    return fields


def vtk_boundary_area(grid):
    surface = vtk.vtkDataSetSurfaceFilter()
    surface.SetInputData(grid)
    triangles = vtk.vtkTriangleFilter()
    triangles.SetInputConnection(surface.GetOutputPort())
    triangles.Update()
    out = triangles.GetOutput()
    total = 0.0
    for c in range(out.GetNumberOfCells()):
        cell = out.GetCell(c)
        if cell.GetCellType() == vtk.VTK_TRIANGLE:
            total += cell.ComputeArea()
        elif cell.GetCellType() == vtk.VTK_LINE:
            p0, p1 = out.GetPoint(cell.GetPointId(0)), out.GetPoint(cell.GetPointId(1))
            total += math.dist(p0, p1)
    return total


def run(*command, expect=0):
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != expect:
        sys.exit(f"FAIL: {' '.join(command)} exited {result.returncode} (expected {expect})\n{result.stdout}\n"
                 f"{result.stderr}")
    return result


def check(strata, path, expect_fields, planar=False, options=()):
    grid, multiblock = vtk_read(path)
    info = json.loads(run(strata, "info", "--json", *options, path).stdout)
    failures = []
    if info["cells"] != grid.GetNumberOfCells():
        failures.append(f"cells: strata {info['cells']}, VTK {grid.GetNumberOfCells()}")
    if info["points"] != grid.GetNumberOfPoints():
        failures.append(f"points: strata {info['points']}, VTK {grid.GetNumberOfPoints()}")
    ours = {(f["name"], f["association"]): f["range"] for f in info["fields"] if f["name"] != "ObjectId"}
    theirs = vtk_fields(grid, multiblock)
    if set(ours) != set(theirs):
        failures.append(f"fields: strata {sorted(ours)}, VTK {sorted(theirs)}")
    for key in set(ours) & set(theirs):
        for a, b in zip(ours[key], theirs[key]):
            if abs(a - b) > 1e-9 * max(1.0, abs(b)):
                failures.append(f"range of {key}: strata {ours[key]}, VTK {theirs[key]}")
                break
    missing = [f for f in expect_fields if f not in ours]
    if missing:
        failures.append(f"expected fields missing: {missing}")
    if not planar:
        area = json.loads(run(strata, "boundary", "--json", *options, path).stdout)["area"]
        peer = vtk_boundary_area(grid)
        if abs(area / peer - 1) > TOLERANCE:
            failures.append(f"boundary area: strata {area}, VTK {peer}")
        # strata's cells in VTK's vertex order: VTK finds every signed volume positive.
        converted = path + ".vtu"
        run(strata, "convert", *options, path, converted)
        reader = vtk.vtkXMLUnstructuredGridReader()
        reader.SetFileName(converted)
        sizes = vtk.vtkCellSizeFilter()
        sizes.SetInputConnection(reader.GetOutputPort())
        sizes.Update()
        volumes = vtk_to_numpy(sizes.GetOutput().GetCellData().GetArray("Volume"))
        if volumes.min() <= 0:
            failures.append(f"VTK finds {int((volumes <= 0).sum())} cells of strata's with volume <= 0")
    print(f"{os.path.basename(path)}: {info['cells']} cells, {info['points']} points, {len(ours)} fields"
          + ("" if planar else f", boundary area {area:.6g}") + (" FAIL" if failures else " ok"))
    return failures


def run_checks(name, checks):
    """Parses --strata PATH [--keep DIR], runs checks(strata, directory) -> failures in DIR or a
    temporary folder, and exits with the failures or prints that `name` is ok."""
    parser = argparse.ArgumentParser()
    parser.add_argument("--strata", required=True)
    parser.add_argument("--keep")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        directory = args.keep or tmp
        os.makedirs(directory, exist_ok=True)
        failures = checks(args.strata, directory)
    if failures:
        sys.exit("FAIL:\n  " + "\n  ".join(failures))
    print(f"{name}: ok")


def checks(strata, directory):
    hybrid, quads, hex20 = (os.path.join(directory, n) for n in ("hybrid.e", "quads.exo", "hex20.e"))
    hybrid_file(hybrid)
    quad_file(quads)
    hex20_file(hex20)
    failures = []
    failures += check(strata, hybrid, [("vel_", "point"), ("temperature", "point"), ("pressure", "cell"),
                                       ("energy", "global")])
    failures += check(strata, quads, [("u", "point"), ("phi", "point")], planar=True)
    # As its corners (VTK's reader keeps the 20-node cells whole; nonlinear_interop.py
    # compares the tessellation of level 1, the default, against VTK's).
    failures += check(strata, hex20, [], options=("--subdivision", "0"))
    # The quadratic block's warning reaches the user.
    warning = run(strata, "info", "--subdivision", "0", hex20).stderr
    if "straight" not in warning:
        failures.append(f"no warning for the HEX20 block: {warning!r}")
    return failures


if __name__ == "__main__":
    run_checks("exodus interop", checks)
