#!/usr/bin/python3
"""strata's field filters against VTK's on the same files (python3-vtk9):
cell-to-point and point-to-cell against vtkCellDataToPointData and vtkPointDataToCellData
(values within 1e-6), warp against vtkWarpVector (points within 1e-6, boundary area
within 0.1 %), and the calculator against NumPy.

usage: derive_vtk.py --strata PATH --workdir DIR"""
import argparse, json, os, subprocess, sys, unittest

import numpy as np
import vtkmodules.all as vtk
from vtkmodules.util import numpy_support as ns

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import vtu_interop as vi  # noqa: E402  (its VTK reader and writer)

ARGS = None


def work(name):
    os.makedirs(ARGS.workdir, exist_ok=True)
    return os.path.join(ARGS.workdir, name)


def arrays(data):
    return vi.vtk_arrays(data)


def vtk_filter(filter_, grid):
    filter_.SetInputData(grid)
    filter_.Update()
    return filter_.GetOutput()


def surface_area(grid):
    surface = vtk_filter(vtk.vtkDataSetSurfaceFilter(), grid)
    triangles = vtk_filter(vtk.vtkTriangleFilter(), surface)
    properties = vtk.vtkMassProperties()
    properties.SetInputData(triangles)
    properties.Update()
    return properties.GetSurfaceArea()


class FieldFilters(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        # A jittered mixed box (hexahedra, tetrahedra, pyramids, prisms), with VTK's own
        # cell fields made from its point fields, and a displacement of three components.
        base = work("box.vtu")
        vi.run("generate", "box", "--shape", "mixed", "--n", "6", "--jitter", "0.2", "-o", base)
        grid = vi.read_with_vtk(base)
        with_cells = vtk_filter(vtk.vtkPointDataToCellData(), grid)
        with_cells.GetPointData().ShallowCopy(grid.GetPointData())
        xyz = ns.vtk_to_numpy(grid.GetPoints().GetData()).astype(np.float64)
        displacement = np.stack([np.sin(3 * xyz[:, 1]), xyz[:, 0] * xyz[:, 2], 0.5 * xyz[:, 0] ** 2], axis=1) * 0.1
        d = ns.numpy_to_vtk(displacement.astype(np.float32), deep=True)
        d.SetName("displacement")
        with_cells.GetPointData().AddArray(d)
        cls.path = work("fields.vtu")
        vi.write_with_vtk(with_cells, cls.path, "appended", False, True, True)
        cls.grid = vi.read_with_vtk(cls.path)

    def test_cell_to_point_matches_vtk(self):
        out = work("c2p.vtu")
        vi.run("cell-to-point", self.path, "--fields", "gauss", "-o", out)
        mine = arrays(vi.read_with_vtk(out).GetPointData())
        only_cells = vtk.vtkUnstructuredGrid()
        only_cells.DeepCopy(self.grid)
        only_cells.GetPointData().RemoveArray("gauss")
        theirs = arrays(vtk_filter(vtk.vtkCellDataToPointData(), only_cells).GetPointData())
        np.testing.assert_allclose(mine["gauss"], theirs["gauss"], rtol=0, atol=1e-6)

    def test_point_to_cell_matches_vtk(self):
        out = work("p2c.vtu")
        vi.run("point-to-cell", self.path, "--fields", "distance", "-o", out)
        mine = arrays(vi.read_with_vtk(out).GetCellData())
        theirs = arrays(vtk_filter(vtk.vtkPointDataToCellData(), self.grid).GetCellData())
        np.testing.assert_allclose(mine["distance"], theirs["distance"], rtol=0, atol=1e-6)

    def test_warp_matches_vtk(self):
        out = work("warped.vtu")
        vi.run("warp", self.path, "--vector", "displacement", "--scale", "2.5", "-o", out)
        mine = vi.read_with_vtk(out)
        warp = vtk.vtkWarpVector()
        warp.SetInputData(self.grid)
        warp.SetInputArrayToProcess(0, 0, 0, vtk.vtkDataObject.FIELD_ASSOCIATION_POINTS, "displacement")
        warp.SetScaleFactor(2.5)
        warp.Update()
        theirs = warp.GetOutput()
        np.testing.assert_allclose(ns.vtk_to_numpy(mine.GetPoints().GetData()),
                                   ns.vtk_to_numpy(theirs.GetPoints().GetData()), rtol=0, atol=1e-6)
        area = json.loads(vi.run("boundary", out, "--json").stdout)["area"]
        self.assertAlmostEqual(area, surface_area(theirs), delta=1e-3 * area)

    def test_calculator_matches_numpy(self):
        out = work("calc.vtu")
        expression = "sqrt(abs(gauss - coordsX^2)) + max(distance, 0.4) * displacement_Y - mag(displacement) / 2"
        vi.run("calculator", self.path, "-e", expression, "--result", "r", "-o", out)
        got = arrays(vi.read_with_vtk(out).GetPointData())["r"]
        p = arrays(self.grid.GetPointData())
        xyz = ns.vtk_to_numpy(self.grid.GetPoints().GetData()).astype(np.float64)
        g, dist, disp = (p[k].astype(np.float64) for k in ("gauss", "distance", "displacement"))
        want = np.sqrt(np.abs(g - xyz[:, 0] ** 2)) + np.maximum(dist, 0.4) * disp[:, 1] - \
            np.linalg.norm(disp, axis=1) / 2
        np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-12)

    def test_calculator_over_cells_uses_cell_centres(self):
        out = work("calc_cells.vtu")
        vi.run("calculator", self.path, "--cells", "-e", "coordsZ * 10 + distance", "--result", "c", "-o", out)
        got = arrays(vi.read_with_vtk(out).GetCellData())["c"]
        centres = vtk_filter(vtk.vtkCellCenters(), self.grid)
        z = ns.vtk_to_numpy(centres.GetPoints().GetData())[:, 2].astype(np.float64)
        # vtkCellCenters gives parametric centres; strata the vertex average: equal for
        # the simplices and within the jitter for the others, so compare on the tetrahedra.
        types = ns.vtk_to_numpy(self.grid.GetCellTypesArray())
        tets = types == 10
        want = z * 10 + arrays(self.grid.GetCellData())["distance"].astype(np.float64)
        np.testing.assert_allclose(got[tets], want[tets], rtol=0, atol=1e-5)

    def test_contour_of_a_cell_field_is_the_contour_of_its_point_average(self):
        c2p = work("c2p_all.vtu")
        only = vtk.vtkUnstructuredGrid()
        only.DeepCopy(self.grid)
        only.GetPointData().RemoveArray("gauss")
        vi.write_with_vtk(only, work("cells_only.vtu"), "appended", False, True, True)
        a = json.loads(vi.run("contour", work("cells_only.vtu"), "--field", "gauss", "--values", "0.5",
                              "--json").stdout)
        vi.run("cell-to-point", work("cells_only.vtu"), "-o", c2p)
        b = json.loads(vi.run("contour", c2p, "--field", "gauss", "--values", "0.5", "--json").stdout)
        self.assertGreater(a["triangles"], 0)
        self.assertEqual(a["triangles"], b["triangles"])
        self.assertAlmostEqual(a["area"], b["area"], places=9)


def main():
    global ARGS
    parser = argparse.ArgumentParser()
    parser.add_argument("--strata", required=True)
    parser.add_argument("--workdir", required=True)
    ARGS, rest = parser.parse_known_args()
    vi.ARGS = ARGS
    unittest.main(argv=[sys.argv[0], *rest], verbosity=2)


if __name__ == "__main__":
    main()
