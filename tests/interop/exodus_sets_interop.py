#!/usr/bin/python3
"""Exodus node sets, side sets and time series: strata against VTK 9.1 on the same files.

Writes Exodus files with Sandia's Exodus library (exodus_interop.py's writer): a volume of
hexahedra, wedges and tetrahedra with named and unnamed node sets and side sets on every side
number of each shape, and a planar quad mesh with a side set of edges. For each set it checks
that `strata convert --node-sets --side-sets` gives the cells (ObjectType 2 or 3, ObjectId the
set's id) that vtkExodusIIReader gives with its sets turned on: the same cell count, the same
number of distinct points, and the same total area (length, for edges), and that `strata info`
lists every set with its size, read as cells or not. Malformed sets (a node id, an element or a
side out of range) exit 2 naming the file, the set and the entry. Then `strata convert
--all-steps IN.e OUT.pvd` writes the time steps as a series whose .pvd lists the file's times
(read as ParaView's vtkPVDReader reads it) and whose .vtu files VTK reads with each step's
values, and that strata reads back.
Usage: exodus_sets_interop.py --strata PATH [--keep DIR]
"""
import json
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from exodus_interop import ExodusWriter, grid_nodes, quad_lattice, run, run_checks  # noqa: E402

EX_NODE_SET, EX_SIDE_SET = 2, 3


def volume_file(path, node_sets=None, side_sets=None):
    """2x2 hexahedra under 2x2x2 wedges (Exodus order), and a cube of 6 tets beside them."""
    nx, ny, nz = 3, 3, 3
    node = lambda i, j, k: 1 + i + nx * (j + ny * k)
    hexes, wedges = [], []
    for j in range(ny - 1):
        for i in range(nx - 1):
            hexes += [node(i, j, 0), node(i + 1, j, 0), node(i + 1, j + 1, 0), node(i, j + 1, 0),
                      node(i, j, 1), node(i + 1, j, 1), node(i + 1, j + 1, 1), node(i, j + 1, 1)]
            wedges += [node(i, j, 1), node(i + 1, j, 1), node(i, j + 1, 1), node(i, j, 2), node(i + 1, j, 2), node(i, j + 1, 2)]
            wedges += [node(i + 1, j, 1), node(i + 1, j + 1, 1), node(i, j + 1, 1),
                       node(i + 1, j, 2), node(i + 1, j + 1, 2), node(i, j + 1, 2)]
    xyz = grid_nodes(nx, ny, nz)
    base = len(xyz) // 3
    for (x, y, z) in [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]:
        xyz += [x * 1.5 + 10, y, z * 0.7]
    tets = []
    for t in [(0, 1, 2, 6), (0, 2, 3, 6), (0, 3, 7, 6), (0, 7, 4, 6), (0, 4, 5, 6), (0, 5, 1, 6)]:
        tets += [base + 1 + v for v in t]
    blocks = [(1, "HEX8", 8, hexes), (2, "WEDGE6", 6, wedges), (3, "TETRA4", 4, tets)]
    hex_count, wedge_count = len(hexes) // 8, len(wedges) // 6
    if node_sets is None:
        top = [node(i, j, nz - 1) for j in range(ny) for i in range(nx)]
        node_sets = [(10, "top", top), (11, "", [1, 2, base + 1])]
    if side_sets is None:
        hex_elements = list(range(1, hex_count + 1))
        wedge_elements = list(range(hex_count + 1, hex_count + wedge_count + 1))
        tet_elements = list(range(hex_count + wedge_count + 1, hex_count + wedge_count + 7))
        # Every side of the first hex, the bottom of all; every side of two wedges; all tet sides.
        side_sets = [
            (20, "bottom", hex_elements, [5] * hex_count),
            (21, "hex_sides", [1] * 6, [1, 2, 3, 4, 5, 6]),
            (22, "wedge_sides", [wedge_elements[0]] * 5 + [wedge_elements[3]] * 5, [1, 2, 3, 4, 5] * 2),
            (23, "", [e for e in tet_elements for _ in range(4)], [1, 2, 3, 4] * len(tet_elements)),
        ]
    w = ExodusWriter(path, 3, xyz, blocks, node_sets, side_sets)
    nodes = len(xyz) // 3
    w.variables(["temperature"], ["pressure"], [])
    for step, time in [(1, 0.0), (2, 0.5), (3, 1.25)]:
        temperature = [xyz[3 * n] + 10.0 * step for n in range(nodes)]
        pressure = [[float(100 * step + b * 10 + e) for e in range(len(conn) // npe)]
                    for b, (_, _, npe, conn) in enumerate(blocks)]
        w.step(step, time, [temperature], [pressure], [])
    w.close()


def quad_file(path):
    xyz, quads = quad_lattice(4, 3)
    count = len(quads) // 4
    w = ExodusWriter(path, 2, xyz, [(7, "QUAD4", 4, quads)], [(1, "corner", [1])],
                     [(5, "edges", [1, 1, 1, 1, count], [1, 2, 3, 4, 3])])
    w.close()


def measure(grid, cell_ids):
    """Cells, distinct points and total measure (area, length, or count of vertices) of these cells."""
    points, total = set(), 0.0
    for c in cell_ids:
        cell = grid.GetCell(int(c))
        ids = [cell.GetPointId(k) for k in range(cell.GetNumberOfPoints())]
        xyz = [np.array(grid.GetPoint(i)) for i in ids]
        points.update(tuple(p) for p in xyz)
        if len(xyz) == 2:
            total += float(np.linalg.norm(xyz[1] - xyz[0]))
        elif len(xyz) >= 3:
            for k in range(1, len(xyz) - 1):  # a fan: the faces here are planar and convex
                total += 0.5 * float(np.linalg.norm(np.cross(xyz[k] - xyz[0], xyz[k + 1] - xyz[0])))
    return len(cell_ids), len(points), total


def vtk_sets(path):
    """{(type, id): (cells, points, measure)} of the sets as vtkExodusIIReader reads them."""
    r = vtk.vtkExodusIIReader()
    r.SetFileName(path)
    r.UpdateInformation()
    for kind in (vtk.vtkExodusIIReader.NODE_SET, vtk.vtkExodusIIReader.SIDE_SET):
        for i in range(r.GetNumberOfObjects(kind)):
            r.SetObjectStatus(kind, i, 1)
    r.Update()
    out = {}
    for kind, code in ((vtk.vtkExodusIIReader.NODE_SET, EX_NODE_SET), (vtk.vtkExodusIIReader.SIDE_SET, EX_SIDE_SET)):
        group = r.GetOutput().GetBlock({EX_NODE_SET: 7, EX_SIDE_SET: 4}[code])
        for i in range(r.GetNumberOfObjects(kind)):
            set_id = r.GetObjectId(kind, i)
            leaf = group.GetBlock(i) if group is not None else None
            if leaf is None or leaf.GetNumberOfCells() == 0:
                out[(code, set_id)] = (0, 0, 0.0)
                continue
            out[(code, set_id)] = measure(leaf, range(leaf.GetNumberOfCells()))
    return out


def strata_sets(strata, path, directory):
    """The same from strata's cells, through a .vtu that VTK reads."""
    converted = os.path.join(directory, os.path.basename(path) + ".sets.vtu")
    run(strata, "convert", "--node-sets", "--side-sets", path, converted)
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(converted)
    reader.Update()
    grid = reader.GetOutput()
    kinds = vtk_to_numpy(grid.GetCellData().GetArray("ObjectType"))
    ids = vtk_to_numpy(grid.GetCellData().GetArray("ObjectId"))
    out = {}
    for code in (EX_NODE_SET, EX_SIDE_SET):
        for set_id in sorted(set(ids[kinds == code].tolist())):
            out[(code, set_id)] = measure(grid, np.nonzero((kinds == code) & (ids == set_id))[0])
    return out, grid


def check_sets(strata, path, directory):
    failures = []
    theirs = vtk_sets(path)
    ours, _ = strata_sets(strata, path, directory)
    nonempty = {k: v for k, v in theirs.items() if v[0] > 0}
    if set(ours) != set(nonempty):
        failures.append(f"{path}: sets: strata {sorted(ours)}, VTK {sorted(nonempty)}")
    for key in set(ours) & set(nonempty):
        (c, p, m), (vc, vp, vm) = ours[key], nonempty[key]
        if c != vc or p != vp or abs(m - vm) > 1e-6 * max(1.0, vm):  # (VTK's Exodus points are Float32)
            failures.append(f"{path}: set {key}: strata {c} cells, {p} points, measure {m}; VTK {vc}, {vp}, {vm}")
    # strata info lists every set with its size whether or not it reads them.
    info = json.loads(run(strata, "info", "--json", path).stdout)
    listed = {({"node set": EX_NODE_SET, "side set": EX_SIDE_SET}[s["kind"]], s["id"]): s["entries"]
              for s in info.get("sets", [])}
    expected = {key: (value[0]) for key, value in theirs.items()}
    if listed != expected:
        failures.append(f"{path}: strata info lists {listed}, VTK has {expected}")
    print(f"{os.path.basename(path)}: {len(ours)} sets" + (" FAIL" if failures else " ok"))
    return failures


def check_selection(strata, path):
    """--side-sets=NAME,ID reads those sets only; a name the file lacks exits 2."""
    failures = []
    info = json.loads(run(strata, "info", "--json", "--side-sets=bottom,23", path).stdout)
    plain = json.loads(run(strata, "info", "--json", path).stdout)
    extra = info["cells"] - plain["cells"]
    if extra != 4 + 24:
        failures.append(f"--side-sets=bottom,23 added {extra} cells, expected 28")
    result = run(strata, "info", "--side-sets=nosuch", path, expect=2)
    if "no side set 'nosuch'" not in result.stderr or "side set 20 ('bottom')" not in result.stderr:
        failures.append(f"unknown set name: {result.stderr!r}")
    return failures


def check_malformed(strata, directory):
    failures = []
    cases = [
        ("node0.e", [(4, "bad", [1, 0, 2])], [], "node set 4 ('bad'), entry 2: node id 0 is outside 1..", "--node-sets"),
        ("node_high.e", [(4, "", [1, 2, 999])], [], "node set 4, entry 3: node id 999 is outside 1..", "--node-sets"),
        ("element_high.e", [], [(6, "s", [1, 500], [1, 1])], "side set 6 ('s'), entry 2: element 500 is outside 1..",
         "--side-sets"),
        ("side_high.e", [], [(6, "s", [1, 2], [1, 7])],
         "side set 6 ('s'), entry 2: element 2 (element 2 of block 1, HEX8) has no side 7 (its sides are 1..6)",
         "--side-sets"),
    ]
    for name, node_sets, side_sets, message, option in cases:
        path = os.path.join(directory, name)
        volume_file(path, node_sets, side_sets)
        result = run(strata, "info", option, path, expect=2)
        if path not in result.stderr or message not in result.stderr:
            failures.append(f"{name}: expected {message!r} naming the file, got {result.stderr!r}")
        # Without the option the sets are not read: the file opens.
        run(strata, "info", path)
    # Sets are Exodus': asking for them of another format is an error, not silence.
    vtu = os.path.join(directory, "plain.vtu")
    run(strata, "convert", os.path.join(directory, cases[0][0]), vtu)
    result = run(strata, "info", "--side-sets", vtu, expect=2)
    if "node sets and side sets are Exodus II's" not in result.stderr:
        failures.append(f"--side-sets on a .vtu: {result.stderr!r}")
    print(f"malformed sets: {len(cases)} files" + (" FAIL" if failures else " ok"))
    return failures


def pvd_entries(pvd):
    """(time, absolute file) of each DataSet, as ParaView's vtkPVDReader reads a .pvd (VTK 9.1's
    Python has no vtkPVDReader: it is ParaView's). The times must come out ascending."""
    root = ET.parse(pvd).getroot()
    assert root.get("type") == "Collection", root.attrib
    entries = [(float(d.get("timestep")), os.path.join(os.path.dirname(pvd), d.get("file")))
               for d in root.iter("DataSet")]
    return sorted(entries, key=lambda e: e[0])


def check_series(strata, path, directory):
    failures = []
    pvd = os.path.join(directory, "series.pvd")
    run(strata, "convert", "--all-steps", path, pvd)
    exodus = vtk.vtkExodusIIReader()
    exodus.SetFileName(path)
    exodus.UpdateInformation()
    exodus.SetAllArrayStatus(vtk.vtkExodusIIReader.NODAL, 1)
    exodus.SetAllArrayStatus(vtk.vtkExodusIIReader.ELEM_BLOCK, 1)
    exodus_times = list(exodus.GetOutputInformation(0).Get(vtk.vtkStreamingDemandDrivenPipeline.TIME_STEPS()))
    entries = pvd_entries(pvd)
    times = [t for (t, _) in entries]
    if times != exodus_times:
        failures.append(f"series times: the .pvd {times}, the Exodus file {exodus_times}")
    for step, (time, file) in enumerate(entries):
        reader = vtk.vtkXMLUnstructuredGridReader()
        reader.SetFileName(file)
        reader.Update()
        grid = reader.GetOutput()
        exodus.SetTimeStep(step)
        exodus.Update()
        append = vtk.vtkAppendFilter()  # the element blocks as one grid
        blocks = exodus.GetOutput().GetBlock(0)
        for b in range(blocks.GetNumberOfBlocks()):
            append.AddInputData(blocks.GetBlock(b))
        append.Update()
        peer = append.GetOutput()
        for name, association in (("temperature", "point"), ("pressure", "cell")):
            data = grid.GetPointData() if association == "point" else grid.GetCellData()
            ours = data.GetArray(name)
            theirs = (peer.GetPointData() if association == "point" else peer.GetCellData()).GetArray(name)
            if ours is None or theirs is None or ours.GetRange() != theirs.GetRange():
                failures.append(f"step {step} (t={time}): {name}: series {ours and ours.GetRange()}, "
                                f"Exodus {theirs and theirs.GetRange()}")
            elif grid.GetNumberOfCells() != peer.GetNumberOfCells():
                failures.append(f"step {step}: {grid.GetNumberOfCells()} cells, Exodus {peer.GetNumberOfCells()}")
    # strata reads its own series back: the same times, and --time picks the step.
    info = json.loads(run(strata, "info", "--json", "--time", str(exodus_times[1]), pvd).stdout)
    if info.get("times") != exodus_times or info.get("step") != 1:
        failures.append(f"strata info of the series: times {info.get('times')}, step {info.get('step')}")
    print(f"series: {len(times)} steps" + (" FAIL" if failures else " ok"))
    # Without --all-steps: the one step --step names.
    run(strata, "convert", "--step", "2", path, os.path.join(directory, "one.pvd"))
    one_times = [t for (t, _) in pvd_entries(os.path.join(directory, "one.pvd"))]
    if one_times != exodus_times[2:3]:
        failures.append(f"--step 2 series: times {one_times}, expected {exodus_times[2:3]}")
    result = run(strata, "convert", "--all-steps", path, os.path.join(directory, "x.vtu"), expect=2)
    if "must be a .pvd" not in result.stderr:
        failures.append(f"--all-steps to a .vtu: {result.stderr!r}")
    return failures


def checks(strata, directory):
    volume, quads = os.path.join(directory, "volume.e"), os.path.join(directory, "quads.exo")
    volume_file(volume)
    quad_file(quads)
    failures = []
    failures += check_sets(strata, volume, directory)
    failures += check_sets(strata, quads, directory)
    failures += check_selection(strata, volume)
    failures += check_malformed(strata, directory)
    failures += check_series(strata, volume, directory)
    return failures


if __name__ == "__main__":
    run_checks("exodus sets interop", checks)
