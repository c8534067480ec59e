#!/usr/bin/python3
"""strata's parallel .pvtu reading and writing checked against VTK 9 (python3-vtk9).

(a) VTK's vtkXMLPUnstructuredGridWriter writes a mixed grid in pieces (SetNumberOfPieces,
    SetStartPiece/EndPiece, WriteSummaryFile; vtkExtractUnstructuredGridPiece cuts them),
    also with more pieces than cells (empty pieces); `strata info --json` must report what
    VTK's vtkXMLPUnstructuredGridReader reads, and `strata convert` to .vtu and to .pvtu must
    give files that VTK reads back with identical points, cells and values, once the points
    that pieces repeat are merged (strata reads one mesh, however the file is split).
(b) VTK reads the .pvtu files `strata convert --pieces N` writes (an empty piece among
    them): every cell has the same type, vertex coordinates and values as in the input.

usage: pvtu_interop.py --strata PATH --workdir DIR"""
import argparse, os, sys, unittest

import numpy as np
import vtkmodules.all as vtk
from vtkmodules.util import numpy_support as ns

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import vtu_interop as vi  # noqa: E402  (its grid builder, VTK readers and array helpers)

ARGS = None


def work(name):
    os.makedirs(ARGS.workdir, exist_ok=True)
    return os.path.join(ARGS.workdir, name)


def read_pvtu_with_vtk(path):
    complaints = vi.VtkComplaints()
    reader = complaints.watch(vtk.vtkXMLPUnstructuredGridReader())
    reader.SetFileName(path)
    reader.Update()
    if complaints.messages or reader.GetErrorCode() != 0:
        raise AssertionError(f"VTK could not read {path}: {complaints.messages}")
    return reader.GetOutput()


def write_pieces_with_vtk(grid, path, pieces, mode="appended", compress=False):
    cut = vtk.vtkExtractUnstructuredGridPiece()
    cut.SetInputData(grid)
    writer = vtk.vtkXMLPUnstructuredGridWriter()
    writer.SetInputConnection(cut.GetOutputPort())
    writer.SetFileName(path)
    writer.SetNumberOfPieces(pieces)
    writer.SetStartPiece(0)
    writer.SetEndPiece(pieces - 1)
    writer.SetWriteSummaryFile(1)
    {"ascii": writer.SetDataModeToAscii, "binary": writer.SetDataModeToBinary,
     "appended": writer.SetDataModeToAppended}[mode]()
    writer.SetCompressorTypeToZLib() if compress else writer.SetCompressorTypeToNone()
    if not writer.Write():
        raise AssertionError(f"VTK failed to write {path}")


def welded(grid):
    """`grid` (VTK's reading of pieces, which repeats the points pieces share) with each
    point that has the coordinates of an earlier one replaced by it, as strata reads pieces
    (none of these grids repeats a point within one piece)."""
    if grid.GetNumberOfPoints() == 0:
        return grid
    xyz = ns.vtk_to_numpy(grid.GetPoints().GetData())
    _, first, inverse = np.unique(xyz, axis=0, return_index=True, return_inverse=True)
    kept = np.sort(first)  # the first copy of each point, in file order
    rank = np.empty(len(first), np.int64)
    rank[np.argsort(first)] = np.arange(len(first))
    remap = rank[inverse.ravel()]
    out = vtk.vtkUnstructuredGrid()
    points = vtk.vtkPoints()
    points.SetData(ns.numpy_to_vtk(xyz[kept].copy(), deep=True))
    out.SetPoints(points)
    types, connectivity, offsets = vi.cell_ids(grid)
    cells = vtk.vtkCellArray()
    cells.SetData(ns.numpy_to_vtkIdTypeArray(offsets.copy(), deep=True),
                  ns.numpy_to_vtkIdTypeArray(remap[connectivity].astype(np.int64), deep=True))
    out.SetCells(ns.numpy_to_vtk(types.astype(np.uint8), deep=True, array_type=vtk.VTK_UNSIGNED_CHAR), cells)
    for name, values in vi.vtk_arrays(grid.GetPointData()).items():
        array = ns.numpy_to_vtk(np.ascontiguousarray(values[kept]), deep=True)
        array.SetName(name)
        out.GetPointData().AddArray(array)
    out.GetCellData().ShallowCopy(grid.GetCellData())
    out.GetFieldData().ShallowCopy(grid.GetFieldData())
    return out


def assert_same_grid(test, back, grid, field_data=True):
    """Equal points, cells and arrays (with their types) in the same order."""
    test.assertEqual(back.GetNumberOfPoints(), grid.GetNumberOfPoints())
    test.assertEqual(back.GetNumberOfCells(), grid.GetNumberOfCells())
    if grid.GetNumberOfPoints():
        np.testing.assert_array_equal(ns.vtk_to_numpy(back.GetPoints().GetData()),
                                      ns.vtk_to_numpy(grid.GetPoints().GetData()))
    for mine, theirs in zip(vi.cell_ids(back), vi.cell_ids(grid)):
        np.testing.assert_array_equal(mine, theirs)
    sections = [lambda g: g.GetPointData(), lambda g: g.GetCellData()]
    if field_data:
        sections.append(lambda g: g.GetFieldData())
    for get in sections:
        mine, theirs = vi.vtk_arrays(get(back)), vi.vtk_arrays(get(grid))
        test.assertEqual(sorted(mine), sorted(theirs))
        for name in theirs:
            test.assertEqual(mine[name].dtype, theirs[name].dtype, name)
            np.testing.assert_array_equal(mine[name], theirs[name], name)


def per_cell_vertices(grid, values):
    """values (one row per point) at every cell's vertices, cell by cell, as one array."""
    _, conn, _ = vi.cell_ids(grid)
    return np.asarray(values)[conn]


class VtkWritesStrataReads(unittest.TestCase):
    """(a): pieces and summary files written by VTK, read by strata."""

    def cases(self):
        yield "mixed_4", vi.make_grid(6, True, False)[0], 4, "appended", False
        yield "mixed_3_binary_zlib", vi.make_grid(5, False, True)[0], 3, "binary", True
        yield "one_cell_3", vi.make_grid(1, True, False)[0], 3, "ascii", False  # two empty pieces

    def test_info_and_convert(self):
        for name, grid, pieces, mode, compress in self.cases():
            with self.subTest(case=name):
                path = work(f"vtk_{name}.pvtu")
                write_pieces_with_vtk(grid, path, pieces, mode, compress)
                reference = welded(read_pvtu_with_vtk(path))
                got = vi.info(path)
                self.assertEqual(got["cells"], reference.GetNumberOfCells())
                self.assertEqual(got["points"], reference.GetNumberOfPoints())
                self.assertEqual(got["cells"], grid.GetNumberOfCells())
                arrays = {("point", k): v for k, v in vi.vtk_arrays(reference.GetPointData()).items()}
                arrays.update({("cell", k): v for k, v in vi.vtk_arrays(reference.GetCellData()).items()})
                arrays.update({("global", k): v for k, v in vi.vtk_arrays(reference.GetFieldData()).items()})
                self.assertEqual(sorted(arrays), sorted((f["association"], f["name"]) for f in got["fields"]))
                for f in got["fields"]:
                    self.assertEqual(f["range"], vi.magnitude_range(arrays[(f["association"], f["name"])]), f["name"])

                # One .vtu with exactly what VTK's reader assembled from the pieces.
                merged = work(f"vtk_{name}_strata.vtu")
                vi.run("convert", path, merged)
                assert_same_grid(self, vi.read_with_vtk(merged), reference)
                # And back to a .pvtu (one piece) that VTK's parallel reader takes.
                again = work(f"vtk_{name}_strata.pvtu")
                vi.run("convert", path, again)
                assert_same_grid(self, read_pvtu_with_vtk(again), reference)


class StrataWritesVtkReads(unittest.TestCase):
    """(b): .pvtu files written by `strata convert --pieces`, read by VTK."""

    def check_pieces(self, name, grid, pieces):
        source = work(f"in_{name}.vtu")
        vi.write_with_vtk(grid, source, "appended", False, True, True)
        path = work(f"strata_{name}.pvtu")
        vi.run("convert", source, path, "--pieces", str(pieces))
        for k in range(pieces):
            self.assertTrue(os.path.exists(work(f"strata_{name}/strata_{name}_{k}.vtu")), k)
        back = read_pvtu_with_vtk(path)
        self.assertEqual(back.GetNumberOfCells(), grid.GetNumberOfCells())
        got = vi.info(path)
        self.assertEqual(got["cells"], back.GetNumberOfCells())
        self.assertEqual(got["points"], welded(back).GetNumberOfPoints())
        # Pieces repeat the points they share: compare cell by cell, not point by point.
        mine, theirs = vi.cell_ids(back), vi.cell_ids(grid)
        np.testing.assert_array_equal(mine[0], theirs[0])  # types
        np.testing.assert_array_equal(mine[2], theirs[2])  # offsets
        np.testing.assert_array_equal(per_cell_vertices(back, ns.vtk_to_numpy(back.GetPoints().GetData())),
                                      per_cell_vertices(grid, ns.vtk_to_numpy(grid.GetPoints().GetData())))
        for k, v in vi.vtk_arrays(grid.GetPointData()).items():
            w = vi.vtk_arrays(back.GetPointData())[k]
            self.assertEqual(w.dtype, v.dtype, k)
            np.testing.assert_array_equal(per_cell_vertices(back, w), per_cell_vertices(grid, v), k)
        for section in (lambda g: g.GetCellData(), lambda g: g.GetFieldData()):
            mine, theirs = vi.vtk_arrays(section(back)), vi.vtk_arrays(section(grid))
            self.assertEqual(sorted(mine), sorted(theirs))
            for k in theirs:
                self.assertEqual(mine[k].dtype, theirs[k].dtype, k)
                np.testing.assert_array_equal(mine[k], theirs[k], k)

    def test_three_pieces(self):
        self.check_pieces("mixed", vi.make_grid(6, True, False)[0], 3)

    def test_empty_piece(self):
        self.check_pieces("tiny", vi.make_grid(1, True, False)[0], 3)  # one cell: two empty pieces

    def test_generated_box(self):
        path = work("box.pvtu")
        vi.run("generate", "box", "--shape", "mixed", "--n", "4", "-o", work("box.vtu"))
        vi.run("convert", work("box.vtu"), path)
        back = read_pvtu_with_vtk(path)
        assert_same_grid(self, back, vi.read_with_vtk(work("box.vtu")))


def main():
    global ARGS
    parser = argparse.ArgumentParser()
    parser.add_argument("--strata", required=True)
    parser.add_argument("--workdir", required=True)
    ARGS, rest = parser.parse_known_args()
    vi.ARGS = ARGS  # its run() and info() call strata
    unittest.main(argv=[sys.argv[0], *rest], verbosity=2)


if __name__ == "__main__":
    main()
