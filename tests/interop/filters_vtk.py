#!/usr/bin/python3
"""strata's contour and slice against VTK's on the same grids and values: triangle areas
agree within 0.1 %, and with the analytic areas where there are some.

usage: filters_vtk.py --strata PATH --workdir DIR"""
import argparse, json, math, os, subprocess, sys, unittest
import vtkmodules.all as vtk

ARGS = None
TOLERANCE = 1e-3  # relative


def strata(*args):
    r = subprocess.run([ARGS.strata, *args], capture_output=True, text=True, timeout=600)
    if r.returncode != 0:
        raise AssertionError(f"strata {' '.join(args)}: {r.stderr}")
    return r.stdout


def work(name):
    os.makedirs(ARGS.workdir, exist_ok=True)
    return os.path.join(ARGS.workdir, name)


def read(path):
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput()


def area(polydata):
    tri = vtk.vtkTriangleFilter()
    tri.SetInputData(polydata)
    tri.Update()
    total = 0.0
    out = tri.GetOutput()
    for c in range(out.GetNumberOfCells()):
        total += out.GetCell(c).ComputeArea()
    return total


def vtk_contour(ug, field, values, linear):
    f = vtk.vtkContour3DLinearGrid() if linear else vtk.vtkContourGrid()
    f.SetInputData(ug)
    f.SetInputArrayToProcess(0, 0, 0, vtk.vtkDataObject.FIELD_ASSOCIATION_POINTS, field)
    if linear:
        f.MergePointsOn()
    f.SetNumberOfContours(len(values))
    for i, v in enumerate(values):
        f.SetValue(i, v)
    f.Update()
    return f.GetOutput()


def vtk_cut(ug, origin, normal):
    plane = vtk.vtkPlane()
    plane.SetOrigin(*origin)
    plane.SetNormal(*normal)
    c = vtk.vtkCutter()
    c.SetInputData(ug)
    c.SetCutFunction(plane)
    c.Update()
    return c.GetOutput()


class Contour(unittest.TestCase):
    def check(self, path, field, values, linear_peer, analytic=None):
        ours = json.loads(strata("contour", path, "--field", field, "--values", ",".join(map(str, values)), "--json",
                                 "-o", path + ".contour.vtp"))
        ug = read(path)
        peers = [vtk_contour(ug, field, values, False)]
        if linear_peer:
            peers.append(vtk_contour(ug, field, values, True))
        for peer in peers:
            theirs = area(peer)
            self.assertAlmostEqual(ours["area"] / theirs, 1.0, delta=TOLERANCE, msg=f"{path} {values}")
        if analytic:
            self.assertAlmostEqual(ours["area"] / analytic, 1.0, delta=0.01)
        # VTK reads what strata wrote.
        r = vtk.vtkXMLPolyDataReader()
        r.SetFileName(path + ".contour.vtp")
        r.Update()
        self.assertEqual(r.GetOutput().GetNumberOfPolys(), ours["triangles"])
        self.assertAlmostEqual(area(r.GetOutput()) / ours["area"], 1.0, delta=1e-5)

    def test_tets_gauss(self):
        path = work("tet.vtu")
        strata("generate", "box", "--shape", "tet", "--n", "24", "--jitter", "0.2", "-o", path)
        self.check(path, "gauss", [0.43], True)
        self.check(path, "gauss", [0.2, 0.43, 0.66], True)

    def test_tets_sphere(self):
        path = work("tet_sphere.vtu")
        strata("generate", "box", "--shape", "tet", "--n", "30", "-o", path)
        self.check(path, "distance", [0.3], True, analytic=4 * math.pi * 0.09)

    def test_mixed_cells(self):
        path = work("mixed.vtu")
        # Hexahedra: VTK's marching cubes and strata's tetrahedra differ at second order in
        # the cell size, so a grid fine enough keeps them within the tolerance.
        strata("generate", "box", "--shape", "mixed", "--n", "40", "--jitter", "0.1", "-o", path)
        self.check(path, "gauss", [0.43], False)

    def test_shell(self):
        path = work("shell.vtu")
        strata("generate", "shell", "--mt", "16", "--nr", "16", "-o", path)
        self.check(path, "temperature", [0.7], False)


class Slice(unittest.TestCase):
    def check(self, path, origin, normal, analytic=None):
        plane = ",".join(map(str, list(origin) + list(normal)))
        ours = json.loads(strata("slice", path, "--plane", plane, "--json"))
        theirs = area(vtk_cut(read(path), origin, normal))
        self.assertAlmostEqual(ours["area"] / theirs, 1.0, delta=TOLERANCE)
        if analytic:
            self.assertAlmostEqual(ours["area"] / analytic, 1.0, delta=1e-5)

    def test_box_shapes(self):
        for shape in ("tet", "hex", "wedge", "pyramid", "mixed"):
            path = work(f"slice_{shape}.vtu")
            strata("generate", "box", "--shape", shape, "--n", "12", "--jitter", "0.2", "-o", path)
            self.check(path, (0.5, 0.5, 0.5), (0.3, 0.4, 0.866))
            self.check(path, (0.5, 0.37, 0.5), (0, 1, 0), analytic=1.0)

    def test_shell(self):
        path = work("slice_shell.vtu")
        strata("generate", "shell", "--mt", "12", "--nr", "8", "-o", path)
        self.check(path, (0, 0, 0.1), (0.2, 0.1, 1))


if __name__ == "__main__":
    p = argparse.ArgumentParser()
    p.add_argument("--strata", required=True)
    p.add_argument("--workdir", required=True)
    ARGS, rest = p.parse_known_args()
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)
