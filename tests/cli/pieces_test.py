#!/usr/bin/python3
"""Every command sees one mesh, whatever the file is split into: each filter on a .pvtu of
pieces gives what it gives on the .vtu they were cut from. And the fields a user colours by
go through the filters: slices and contours carry cell fields, contours every field.

usage: pieces_test.py --strata PATH --workdir DIR"""
import argparse, json, os, sys, unittest

import render_test
from render_test import run, work


def report(*args):
    return json.loads(run(*args, "--json").stdout)


def fields(path):
    return {(f["association"], f["name"]): f for f in report("info", path)["fields"]}


# Each filter as a user runs it, on the input given first.
FILTERS = {
    "boundary": ["boundary"],
    "clip": ["clip", "--plane", "0.5,0.5,0.5,1,0.3,0"],
    "clip_cells": ["clip", "--plane", "0.5,0.5,0.5,1,0.3,0", "--cells"],
    "slice": ["slice", "--plane", "0.4,0.5,0.5,0,0.2,1"],
    "contour": ["contour", "--field", "gauss", "--values", "0.3,0.6"],
    "threshold": ["threshold", "--field", "gauss", "--range", "0.2,0.6", "--criterion", "any"],
    "edges": ["edges"],
}


class PiecesAreOneMesh(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.inputs = {}
        # (Hexahedra unjittered: a warped face is split into triangles by point number.)
        for shape, jitter in (("tet", "0.2"), ("hex", "0")):
            whole = work(f"{shape}.vtu")
            run("generate", "box", "--shape", shape, "--n", "8", "--jitter", jitter, "-o", whole)
            parts = work(f"{shape}_parts.pvtu")
            run("partition", whole, "-n", "4", "-o", parts)
            cls.inputs[shape] = (whole, parts)

    def assert_same_report(self, whole, parts, label):
        for key, value in whole.items():
            if key.endswith("_s"):  # times
                continue
            if isinstance(value, float):
                self.assertAlmostEqual(parts[key], value, delta=1e-6 * max(1.0, abs(value)), msg=f"{label}: {key}")
            else:
                self.assertEqual(parts[key], value, f"{label}: {key}")

    def test_info_counts_the_points_once(self):
        for shape, (whole, parts) in self.inputs.items():
            a, b = report("info", whole), report("info", parts)
            self.assertEqual(b["points"], a["points"], shape)
            self.assertEqual(b["cells"], a["cells"], shape)
            self.assertEqual(b["bounds"], a["bounds"], shape)

    def test_every_filter_on_tetrahedra(self):
        whole, parts = self.inputs["tet"]
        for name, args in FILTERS.items():
            with self.subTest(filter=name):
                self.assert_same_report(report(args[0], whole, *args[1:]), report(args[0], parts, *args[1:]), name)

    def test_every_filter_on_hexahedra(self):
        # Cutting a hexahedron goes through tetrahedra split by point number, and the pieces
        # number the points otherwise: cuts have the same area but other triangles, and
        # contours the same surface to within the split.
        whole, parts = self.inputs["hex"]
        for name, args in FILTERS.items():
            with self.subTest(filter=name):
                a, b = report(args[0], whole, *args[1:]), report(args[0], parts, *args[1:])
                if name == "contour":
                    self.assertAlmostEqual(b["area"], a["area"], delta=0.01 * a["area"])
                elif name in ("clip", "slice"):
                    self.assertAlmostEqual(b["area"], a["area"], delta=1e-6 * a["area"])
                elif name == "clip_cells":  # the kept volume, of the kept cells and the cut ones' tetrahedra
                    self.assertAlmostEqual(self.clipped_volume(parts), self.clipped_volume(whole), places=9)
                else:
                    self.assert_same_report(a, b, name)

    def clipped_volume(self, path):
        out = work(os.path.basename(path) + "_clipped.vtu")
        run(*FILTERS["clip_cells"][:1], path, *FILTERS["clip_cells"][1:], "-o", out)
        volume = [m for m in report("quality", out)["metrics"] if m["name"] == "volume"][0]
        return volume["mean"] * volume["cells"]

    def test_boundary_of_the_unit_cube_is_six(self):
        for shape, (_, parts) in self.inputs.items():
            self.assertAlmostEqual(report("boundary", parts)["area"], 6.0, places=5, msg=shape)

    def test_quality(self):
        whole, parts = self.inputs["tet"]
        a = {m["name"]: m for m in report("quality", whole)["metrics"]}
        b = {m["name"]: m for m in report("quality", parts)["metrics"]}
        self.assertEqual(sorted(a), sorted(b))
        for name in a:
            for key in ("cells", "min", "max"):
                self.assertAlmostEqual(b[name][key], a[name][key], places=9, msg=f"{name} {key}")


class FieldsGoThroughFilters(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.spheres = work("spheres.vtu")  # cell field `material`, point field `distance`
        run("generate", "spheres", "--n", "8", "-o", cls.spheres)

    def test_slice_carries_cell_fields(self):
        out = work("spheres_slice.vtp")
        run("slice", self.spheres, "--plane", "0.5,0.5,0.5,0,0,1", "-o", out)
        f = fields(out)
        self.assertIn(("cell", "material"), f)
        self.assertIn(("point", "distance"), f)
        self.assertEqual(f[("cell", "material")]["type"], "Int32")
        # The plane z = 0.5 goes through the spheres: their materials are on the slice.
        self.assertGreater(f[("cell", "material")]["range"][1], 0)

    def test_contour_carries_every_field_by_default_and_fewer_when_asked(self):
        out = work("spheres_contour.vtp")
        run("contour", self.spheres, "--field", "distance", "--values", "0.05", "-o", out)
        self.assertIn(("cell", "material"), fields(out))
        only = work("spheres_contour_only.vtp")
        run("contour", self.spheres, "--field", "distance", "--values", "0.05", "--carry", "none", "-o", only)
        self.assertEqual(sorted(name for _, name in fields(only)), ["Normals", "distance"])

    def test_render_colours_a_slice_by_a_cell_field(self):
        def colours(*colouring):
            rgba = work("material.rgba")
            r = run("render", self.spheres, "--slice", "0.5,0.5,0.5,0,0,1", *colouring, "--size", "160x120",
                    "--rgba", rgba, "-o", work("material.png"))
            self.assertNotIn("solid colour", r.stderr)
            with open(rgba, "rb") as fh:
                data = fh.read()
            return {data[i:i + 4] for i in range(0, len(data), 4)}

        # Face-on in flat light: the background and one colour per material on the plane
        # (outside the spheres, and in those it cuts), where the solid slice has one.
        self.assertEqual(len(colours()), 2)
        self.assertGreaterEqual(len(colours("--color-by", "material")), 3)


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("--strata", required=True)
    parser.add_argument("--workdir", required=True)
    render_test.ARGS, rest = parser.parse_known_args()
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)
