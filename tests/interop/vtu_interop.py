#!/usr/bin/python3
"""strata's .vtu/.vtp reading and writing checked against VTK 9 (python3-vtk9).

(a) VTK writes files in every variant (ascii, base64, appended raw and base64, zlib, UInt32
    and UInt64 headers, Int32 and Int64 connectivity, both byte orders) with mixed shapes,
    point and cell fields of several types and FieldData; `strata info --json` must report
    the same counts, shapes and field ranges, and `strata convert` must write files that
    VTK reads back with identical points, cells and values.
(b) VTK reads the files `strata generate` writes, in every encoding strata offers.

usage: vtu_interop.py --strata PATH --workdir DIR"""
import argparse, itertools, json, math, os, subprocess, sys, unittest

import numpy as np
import vtkmodules.all as vtk
from vtkmodules.util import numpy_support as ns

ARGS = None
SHAPE_NAMES = {1: "vertex", 3: "line", 5: "triangle", 9: "quad", 10: "tetra", 12: "hexahedron", 13: "wedge",
               14: "pyramid"}


def run(*args):
    r = subprocess.run([ARGS.strata, *args], capture_output=True, text=True, timeout=300)
    if r.returncode != 0:
        raise AssertionError(f"strata {' '.join(args)} exited {r.returncode}: {r.stderr}")
    return r


def info(path):
    return json.loads(run("info", path, "--json").stdout)


def work(name):
    os.makedirs(ARGS.workdir, exist_ok=True)
    return os.path.join(ARGS.workdir, name)


class VtkComplaints:
    """Collects VTK's error and warning events so that a test can insist on none."""

    def __init__(self):
        self.messages = []

    def watch(self, obj):
        for event in ("ErrorEvent", "WarningEvent"):
            obj.AddObserver(event, lambda o, e, *rest: self.messages.append(f"{e} from {o.GetClassName()}"))
        return obj


def read_with_vtk(path, polydata=False):
    complaints = VtkComplaints()
    reader = complaints.watch(vtk.vtkXMLPolyDataReader() if polydata else vtk.vtkXMLUnstructuredGridReader())
    reader.SetFileName(path)
    reader.Update()
    if complaints.messages or reader.GetErrorCode() != 0:
        raise AssertionError(f"VTK could not read {path}: {complaints.messages}")
    return reader.GetOutput()


# ---- A mixed mesh built with VTK ----------------------------------------------------------

CELL_CORNERS = {  # VTK type -> corners of a unit cube in VTK's vertex order
    12: [0, 1, 3, 2, 4, 5, 7, 6],
    13: [0, 1, 2, 4, 5, 6],
    14: [0, 1, 3, 2, 7],
    10: [0, 1, 2, 4],
    9: [0, 1, 3, 2],
    5: [1, 3, 2],
    3: [0, 7],
    1: [5],
}


def make_grid(n, ids32, double_points):
    """n^3 cubes, cube k a different shape in turn; returns the grid and its numpy arrays."""
    m = n + 1
    idx = np.arange(m ** 3)
    pts = np.stack([idx % m, (idx // m) % m, idx // (m * m)], axis=1).astype(np.float64) / n
    pts += 0.01 * np.sin(np.arange(pts.size).reshape(pts.shape))  # irregular coordinates
    pts = pts.astype(np.float64 if double_points else np.float32)
    types, conn, offsets = [], [], [0]
    order = [12, 13, 14, 10, 9, 5, 3, 1]
    for k in range(n ** 3):
        i, j, l = k % n, (k // n) % n, k // (n * n)
        corner = [(i + (c & 1)) + m * (j + ((c >> 1) & 1)) + m * m * (l + (c >> 2)) for c in range(8)]
        t = order[k % len(order)]
        types.append(t)
        conn.extend(corner[c] for c in CELL_CORNERS[t])
        offsets.append(len(conn))
    id_type = np.int32 if ids32 else np.int64
    types, conn, offsets = np.array(types, np.uint8), np.array(conn, id_type), np.array(offsets, id_type)

    grid = vtk.vtkUnstructuredGrid()
    points = vtk.vtkPoints()
    points.SetData(ns.numpy_to_vtk(pts, deep=1))
    grid.SetPoints(points)
    cells = vtk.vtkCellArray()
    if ids32:
        cells.Use32BitStorage()
    else:
        cells.Use64BitStorage()
    vtk_type = vtk.VTK_INT if ids32 else vtk.VTK_LONG_LONG
    cells.SetData(ns.numpy_to_vtk(offsets, deep=1, array_type=vtk_type),
                  ns.numpy_to_vtk(conn, deep=1, array_type=vtk_type))
    grid.SetCells(ns.numpy_to_vtk(types, deep=1, array_type=vtk.VTK_UNSIGNED_CHAR), cells)

    npts, ncells = len(pts), len(types)
    rng = np.random.default_rng(7)
    point_fields = {
        "T": rng.standard_normal(npts).astype(np.float32),
        "velocity": rng.standard_normal((npts, 3)),
        "rank": rng.integers(-2 ** 31, 2 ** 31 - 1, npts, dtype=np.int32),
        "flag": rng.integers(0, 255, npts, dtype=np.uint8),
        "pair": rng.integers(-32768, 32767, (npts, 2), dtype=np.int16),
        "gid": rng.integers(-2 ** 62, 2 ** 62, npts, dtype=np.int64),
    }
    cell_fields = {
        "material": rng.integers(0, 5, ncells, dtype=np.int32),
        "pressure": rng.standard_normal(ncells),
        "code": rng.integers(0, 65535, ncells, dtype=np.uint16),
        "stress": rng.standard_normal((ncells, 9)).astype(np.float32),
        "tiny": rng.integers(-128, 127, ncells, dtype=np.int8),
    }
    global_fields = {"time": np.array([0.125]), "steps": np.array([3, 1, 4], np.int32)}
    for data, fields in ((grid.GetPointData(), point_fields), (grid.GetCellData(), cell_fields),
                         (grid.GetFieldData(), global_fields)):
        for name, values in fields.items():
            array = ns.numpy_to_vtk(values, deep=1)
            array.SetName(name)
            data.AddArray(array)
    arrays = {"points": pts, "types": types, "conn": conn, "offsets": offsets[1:], "point": point_fields,
              "cell": cell_fields, "global": global_fields}
    return grid, arrays


def write_with_vtk(grid, path, mode, compress, header64, ids32, big_endian=False, base64_appended=False):
    writer = vtk.vtkXMLUnstructuredGridWriter()
    writer.SetInputData(grid)
    writer.SetFileName(path)
    {"ascii": writer.SetDataModeToAscii, "binary": writer.SetDataModeToBinary,
     "appended": writer.SetDataModeToAppended}[mode]()
    writer.SetEncodeAppendedData(1 if base64_appended else 0)
    writer.SetCompressorTypeToZLib() if compress else writer.SetCompressorTypeToNone()
    writer.SetHeaderTypeToUInt64() if header64 else writer.SetHeaderTypeToUInt32()
    writer.SetIdTypeToInt32() if ids32 else writer.SetIdTypeToInt64()
    writer.SetByteOrderToBigEndian() if big_endian else writer.SetByteOrderToLittleEndian()
    if not writer.Write():
        raise AssertionError(f"VTK failed to write {path}")


def magnitude_range(values):
    """min and max as strata's value_range(-1) computes them: magnitudes for tuples."""
    values = np.asarray(values, dtype=np.float64)
    if values.ndim == 1:
        return [float(values.min()), float(values.max())]
    mags = []
    for row in values:
        s = 0.0
        for x in row:
            s += float(x) * float(x)
        mags.append(math.sqrt(s))
    return [min(mags), max(mags)]


def vtk_arrays(data):
    """name -> numpy array (tuples as rows) of a vtkFieldData."""
    out = {}
    for k in range(data.GetNumberOfArrays()):
        a = data.GetAbstractArray(k)
        if isinstance(a, vtk.vtkDataArray):
            out[a.GetName()] = ns.vtk_to_numpy(a)
    return out


def cell_ids(grid):
    """(types, connectivity, offsets) of a vtkUnstructuredGrid as numpy arrays, ids as int64."""
    cells = grid.GetCells()
    return (ns.vtk_to_numpy(grid.GetCellTypesArray()).astype(np.int64),
            ns.vtk_to_numpy(cells.GetConnectivityArray()).astype(np.int64),
            ns.vtk_to_numpy(cells.GetOffsetsArray()).astype(np.int64))


class VtkWritesStrataReads(unittest.TestCase):
    """(a): files written by VTK, read by strata and converted back for VTK."""

    @classmethod
    def setUpClass(cls):
        cls.grids = {}
        for ids32, double_points in ((True, False), (False, True)):
            cls.grids[ids32] = make_grid(14, ids32, double_points)  # 2744 cells: several zlib blocks

    def variants(self):
        for mode, compress, header64, ids32 in itertools.product(("ascii", "binary", "appended"), (False, True),
                                                                  (False, True), (True, False)):
            if mode == "ascii" and compress:
                continue
            yield dict(mode=mode, compress=compress, header64=header64, ids32=ids32)
        yield dict(mode="appended", compress=False, header64=True, ids32=False, base64_appended=True)
        yield dict(mode="appended", compress=True, header64=False, ids32=True, base64_appended=True)
        yield dict(mode="appended", compress=False, header64=True, ids32=False, big_endian=True)
        yield dict(mode="binary", compress=True, header64=False, ids32=True, big_endian=True)

    def write_variant(self, v):
        name = "vtk_" + "_".join(f"{k}-{int(x) if isinstance(x, bool) else x}" for k, x in v.items()) + ".vtu"
        path = work(name)
        grid, arrays = self.grids[v["ids32"]]
        write_with_vtk(grid, path, **v)
        return path, grid, arrays

    def test_info_matches_vtk(self):
        for v in self.variants():
            with self.subTest(**v):
                path, grid, a = self.write_variant(v)
                got = info(path)
                self.assertEqual(got["cells"], len(a["types"]))
                self.assertEqual(got["points"], len(a["points"]))
                expected_shapes = {}
                for t in a["types"]:
                    expected_shapes[SHAPE_NAMES[int(t)]] = expected_shapes.get(SHAPE_NAMES[int(t)], 0) + 1
                self.assertEqual(got["shapes"], expected_shapes)
                fields = {(f["name"], f["association"]): f for f in got["fields"]}
                for association, key in (("point", "point"), ("cell", "cell"), ("global", "global")):
                    for name, values in a[key].items():
                        f = fields.pop((name, association))
                        self.assertEqual(f["components"], 1 if values.ndim == 1 else values.shape[1], name)
                        self.assertEqual(f["range"], magnitude_range(values), name)
                self.assertEqual(fields, {})
                p = a["points"].astype(np.float64)
                self.assertEqual(got["bounds"], [float(p[:, 0].min()), float(p[:, 0].max()), float(p[:, 1].min()),
                                                 float(p[:, 1].max()), float(p[:, 2].min()), float(p[:, 2].max())])

    def assert_same_grid(self, back, grid):
        self.assertEqual(back.GetNumberOfPoints(), grid.GetNumberOfPoints())
        self.assertEqual(back.GetNumberOfCells(), grid.GetNumberOfCells())
        np.testing.assert_array_equal(ns.vtk_to_numpy(back.GetPoints().GetData()),
                                      ns.vtk_to_numpy(grid.GetPoints().GetData()))
        for mine, theirs in zip(cell_ids(back), cell_ids(grid)):
            np.testing.assert_array_equal(mine, theirs)
        for get in (lambda g: g.GetPointData(), lambda g: g.GetCellData(), lambda g: g.GetFieldData()):
            mine, theirs = vtk_arrays(get(back)), vtk_arrays(get(grid))
            self.assertEqual(sorted(mine), sorted(theirs))
            for name in theirs:
                self.assertEqual(mine[name].dtype, theirs[name].dtype, name)
                np.testing.assert_array_equal(mine[name], theirs[name], name)

    def test_convert_round_trips_through_vtk(self):
        outputs = [[], ["--encoding", "ascii"], ["--encoding", "binary"], ["--encoding", "binary", "--compress"],
                   ["--compress", "--header32"], ["--header32"]]
        for v, out in zip(self.variants(), itertools.cycle(outputs)):
            with self.subTest(**v, output=" ".join(out)):
                path, grid, _ = self.write_variant(v)
                converted = path.replace(".vtu", "_strata.vtu")
                run("convert", path, converted, *out)
                self.assert_same_grid(read_with_vtk(converted), grid)

    def test_surface_to_polydata(self):
        grid, a = make_grid(4, True, False)
        surface = vtk.vtkUnstructuredGrid()  # only the 0D, 1D and 2D cells, interleaved
        keep = [k for k in range(grid.GetNumberOfCells()) if a["types"][k] in (1, 3, 5, 9)]
        ids = vtk.vtkIdList()
        for k in keep:
            ids.DeepCopy(grid.GetCell(k).GetPointIds())
            surface.InsertNextCell(int(a["types"][k]), ids)
        surface.SetPoints(grid.GetPoints())
        material = ns.numpy_to_vtk(np.arange(len(keep), dtype=np.int32), deep=1)
        material.SetName("order")
        surface.GetCellData().AddArray(material)
        surface.GetPointData().AddArray(grid.GetPointData().GetArray("T"))
        src, dst = work("surface.vtu"), work("surface.vtp")
        write_with_vtk(surface, src, "appended", False, True, False)
        run("convert", src, dst)
        poly = read_with_vtk(dst, polydata=True)
        types = a["types"][keep]
        self.assertEqual(poly.GetNumberOfVerts(), int(np.sum(types == 1)))
        self.assertEqual(poly.GetNumberOfLines(), int(np.sum(types == 3)))
        self.assertEqual(poly.GetNumberOfPolys(), int(np.sum((types == 5) | (types == 9))))
        # VTK numbers PolyData cells verts, lines, polys: the cell field follows that order.
        expected = np.concatenate([np.nonzero(types == 1)[0], np.nonzero(types == 3)[0],
                                   np.nonzero((types == 5) | (types == 9))[0]])
        np.testing.assert_array_equal(ns.vtk_to_numpy(poly.GetCellData().GetArray("order")), expected)
        np.testing.assert_array_equal(ns.vtk_to_numpy(poly.GetPoints().GetData()),
                                      ns.vtk_to_numpy(surface.GetPoints().GetData()))
        for k, cell in enumerate(expected):
            self.assertEqual([poly.GetCell(k).GetPointId(j) for j in range(poly.GetCell(k).GetNumberOfPoints())],
                             [surface.GetCell(int(cell)).GetPointId(j)
                              for j in range(surface.GetCell(int(cell)).GetNumberOfPoints())])

    def test_reads_polydata_vtk_wrote(self):
        # A triangle strip, a pentagon and a polyline as VTK writes them; strata splits them.
        points = vtk.vtkPoints()
        for p in [(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0), (0, 2, 0), (1, 2, 0)]:
            points.InsertNextPoint(p)
        poly = vtk.vtkPolyData()
        poly.SetPoints(points)
        strips, polys, lines = vtk.vtkCellArray(), vtk.vtkCellArray(), vtk.vtkCellArray()
        strips.InsertNextCell(5, [0, 1, 2, 3, 4])
        polys.InsertNextCell(5, [0, 1, 3, 5, 4])
        lines.InsertNextCell(3, [0, 2, 4])
        poly.SetStrips(strips)
        poly.SetPolys(polys)
        poly.SetLines(lines)
        order = ns.numpy_to_vtk(np.array([7, 8, 9], dtype=np.int32), deep=1)  # lines, polys, strips
        order.SetName("order")
        poly.GetCellData().AddArray(order)
        path = work("vtk_written.vtp")
        w = vtk.vtkXMLPolyDataWriter()
        w.SetFileName(path)
        w.SetInputData(poly)
        w.SetDataModeToAppended()
        self.assertEqual(w.Write(), 1)
        j = info(path)
        # 2 line segments, 3 fan triangles, 3 strip triangles.
        self.assertEqual(j["cells"], 8)
        self.assertEqual(j["points"], 6)
        area = 0.0
        tri = vtk.vtkTriangleFilter()
        tri.SetInputData(poly)
        tri.Update()
        for k in range(tri.GetOutput().GetNumberOfCells()):
            c = tri.GetOutput().GetCell(k)
            if c.GetNumberOfPoints() == 3:
                area += c.ComputeArea()
        converted = work("vtk_written_copy.vtp")
        run("convert", path, converted)
        back = read_with_vtk(converted, polydata=True)
        self.assertEqual(back.GetNumberOfLines(), 2)
        self.assertEqual(back.GetNumberOfPolys(), 6)
        np.testing.assert_array_equal(ns.vtk_to_numpy(back.GetCellData().GetArray("order")), [7, 7, 8, 8, 8, 9, 9, 9])
        mass = vtk.vtkMassProperties()
        clean = vtk.vtkTriangleFilter()
        clean.SetInputData(back)
        clean.PassLinesOff()
        clean.Update()
        mass.SetInputData(clean.GetOutput())
        mass.Update()
        self.assertAlmostEqual(mass.GetSurfaceArea(), area, places=5)


class StrataWritesVtkReads(unittest.TestCase):
    """(b): files written by `strata generate`, read by VTK."""

    ENCODINGS = [[], ["--compress"], ["--header32"], ["--compress", "--header32"], ["--encoding", "binary"],
                 ["--encoding", "binary", "--compress", "--header32"], ["--encoding", "ascii"]]

    def check_against_info(self, path):
        grid = read_with_vtk(path)
        got = info(path)
        self.assertEqual(grid.GetNumberOfCells(), got["cells"])
        self.assertEqual(grid.GetNumberOfPoints(), got["points"])
        types = ns.vtk_to_numpy(grid.GetCellTypesArray())
        self.assertEqual({SHAPE_NAMES[int(t)]: int(np.sum(types == t)) for t in np.unique(types)}, got["shapes"])
        arrays = {("point", k): v for k, v in vtk_arrays(grid.GetPointData()).items()}
        arrays.update({("cell", k): v for k, v in vtk_arrays(grid.GetCellData()).items()})
        arrays.update({("global", k): v for k, v in vtk_arrays(grid.GetFieldData()).items()})
        self.assertEqual(sorted(arrays), sorted((f["association"], f["name"]) for f in got["fields"]))
        for f in got["fields"]:
            self.assertEqual(f["range"], magnitude_range(arrays[(f["association"], f["name"])]), f["name"])
        return grid

    def assert_same(self, a, b):
        np.testing.assert_array_equal(ns.vtk_to_numpy(a.GetPoints().GetData()), ns.vtk_to_numpy(b.GetPoints().GetData()))
        for mine, theirs in zip(cell_ids(a), cell_ids(b)):
            np.testing.assert_array_equal(mine, theirs)
        for k, v in vtk_arrays(b.GetPointData()).items():
            np.testing.assert_array_equal(vtk_arrays(a.GetPointData())[k], v)

    def test_generate_box_every_shape_and_encoding(self):
        for shape in ("tet", "hex", "wedge", "pyramid", "mixed"):
            reference = None
            for encoding in self.ENCODINGS:
                with self.subTest(shape=shape, encoding=" ".join(encoding)):
                    path = work(f"gen_{shape}_{'_'.join(e.strip('-') for e in encoding) or 'appended'}.vtu")
                    run("generate", "box", "--shape", shape, "--n", "7", *encoding, "-o", path)
                    grid = self.check_against_info(path)
                    if reference is None:
                        reference = grid
                    else:
                        self.assert_same(grid, reference)

    def test_generate_shell(self):
        for encoding in self.ENCODINGS[:3]:
            with self.subTest(encoding=" ".join(encoding)):
                path = work(f"shell_{len(encoding)}.vtu")
                run("generate", "shell", "--mt", "4", "--nr", "3", *encoding, "-o", path)
                grid = self.check_against_info(path)
                self.assertEqual(grid.GetNumberOfCells(), 20 * 16 * 3)
                self.assertTrue(np.all(ns.vtk_to_numpy(grid.GetCellTypesArray()) == 13))


def main():
    global ARGS
    parser = argparse.ArgumentParser()
    parser.add_argument("--strata", required=True)
    parser.add_argument("--workdir", required=True)
    ARGS, rest = parser.parse_known_args()
    unittest.main(argv=[sys.argv[0], *rest], verbosity=2)


if __name__ == "__main__":
    main()
