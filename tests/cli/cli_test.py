#!/usr/bin/python3
"""End-to-end tests of the strata program: help, JSON output, exit codes, bad input.

usage: cli_test.py --strata PATH --workdir DIR"""
import argparse, json, os, subprocess, sys, unittest

ARGS = None


def run(*args, check=True):
    r = subprocess.run([ARGS.strata, *args], capture_output=True, text=True, timeout=300)
    if check and r.returncode != 0:
        raise AssertionError(f"strata {' '.join(args)} exited {r.returncode}: {r.stderr}")
    return r


def info(path):
    return json.loads(run("info", path, "--json").stdout)


def work(name):
    os.makedirs(ARGS.workdir, exist_ok=True)
    return os.path.join(ARGS.workdir, name)


class Help(unittest.TestCase):
    def test_every_command_has_help(self):
        for cmd in ([], ["info"], ["generate"], ["generate", "shell"], ["generate", "box"], ["generate", "spheres"],
                    ["convert"], ["contour"], ["slice"], ["clip"], ["boundary"], ["threshold"], ["shrink"], ["edges"],
                    ["quality"]):
            r = run(*cmd, "--help")
            self.assertIn("Usage", r.stdout, cmd)

    def test_no_command_is_an_error(self):
        r = run(check=False)
        self.assertNotEqual(r.returncode, 0)


class Generate(unittest.TestCase):
    def test_shell_counts_and_temperature(self):
        path = work("shell.vtu")
        run("generate", "shell", "--mt", "4", "--nr", "3", "-o", path)
        j = info(path)
        self.assertEqual(j["cells"], 20 * 16 * 3)
        self.assertEqual(j["points"], (10 * 16 + 2) * 4)
        self.assertEqual(j["shapes"], {"wedge": 20 * 16 * 3})
        t = [f for f in j["fields"] if f["name"] == "temperature"][0]
        self.assertEqual(t["association"], "point")
        self.assertGreaterEqual(t["range"][0], 0.0)
        self.assertLessEqual(t["range"][1], 1.0)
        for lo, hi in zip(j["bounds"][0::2], j["bounds"][1::2]):
            self.assertAlmostEqual(lo, -1.0, places=5)
            self.assertAlmostEqual(hi, 1.0, places=5)

    def test_box_shapes(self):
        expected = {"tet": {"tetra": 5 * 27}, "hex": {"hexahedron": 27}, "wedge": {"wedge": 54},
                    "pyramid": {"pyramid": 6 * 27}}
        for shape, shapes in expected.items():
            path = work(f"box_{shape}.vtu")
            run("generate", "box", "--shape", shape, "--n", "3", "--jitter", "0.1", "-o", path)
            j = info(path)
            self.assertEqual(j["shapes"], shapes, shape)
            names = sorted(f["name"] for f in j["fields"])
            self.assertEqual(names, ["distance", "gauss"])
        run("generate", "box", "--shape", "mixed", "--n", "6", "-o", work("mixed.vtu"))
        self.assertEqual(set(info(work("mixed.vtu"))["shapes"]), {"tetra", "pyramid", "wedge", "hexahedron"})

    def test_spheres_material(self):
        path = work("spheres.vtu")
        run("generate", "spheres", "--n", "8", "-o", path)
        j = info(path)
        m = [f for f in j["fields"] if f["name"] == "material"][0]
        self.assertEqual((m["association"], m["range"]), ("cell", [0, 3]))

    def test_bad_option_values(self):
        r = run("generate", "box", "--shape", "cone", "-o", work("x.vtu"), check=False)
        self.assertNotEqual(r.returncode, 0)
        r = run("generate", "shell", "--mt", "0", "-o", work("x.vtu"), check=False)
        self.assertNotEqual(r.returncode, 0)


class Convert(unittest.TestCase):
    def test_round_trip_through_every_encoding(self):
        src = work("conv_src.vtu")
        run("generate", "box", "--shape", "mixed", "--n", "4", "--jitter", "0.2", "-o", src)
        ref = info(src)
        for extra in (["--encoding", "ascii"], ["--encoding", "binary"], ["--encoding", "binary", "--compress"],
                      ["--encoding", "appended", "--compress", "--header32"]):
            out = work("conv_" + "_".join(e.strip("-") for e in extra) + ".vtu")
            run("convert", src, out, *extra)
            j = info(out)
            for key in ("cells", "points", "shapes", "bounds"):
                self.assertEqual(j[key], ref[key], (key, extra))
            for a, b in zip(j["fields"], ref["fields"]):
                self.assertEqual(a["name"], b["name"])
                for x, y in zip(a["range"], b["range"]):
                    self.assertAlmostEqual(x, y, places=6)


class Filters(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.box = work("filters_box.vtu")
        run("generate", "box", "--shape", "mixed", "--n", "10", "--jitter", "0.2", "-o", cls.box)

    def json_of(self, *args):
        return json.loads(run(*args, "--json").stdout)

    def test_every_filter_prints_its_json(self):
        surfaces = [
            ("contour", self.box, "--field", "distance", "--values", "0.3"),
            ("contour", self.box, "--field", "distance", "--values", "0.3", "--index", "kd"),
            ("contour", self.box, "--field", "distance", "--values", "0.3", "--index", "interval"),
            ("slice", self.box, "--plane", "0.5,0.5,0.5,0,0,1"),
            ("clip", self.box, "--plane", "0.5,0.5,0.5,1,0,0"),
            ("clip", self.box, "--plane", "0.5,0.5,0.5,1,0,0", "--mode", "element"),
            ("boundary", self.box),
            ("threshold", self.box, "--field", "gauss", "--range", "0.5,2"),
            ("shrink", self.box, "--factor", "0.5"),
        ]
        for args in surfaces:
            j = self.json_of(*args, "-o", work(args[0] + ".vtp"))
            for key in ("triangles", "points", "area", "filter_s", "total_s"):
                self.assertIn(key, j, args)
            self.assertGreater(j["triangles"], 0, args)
        j = self.json_of("edges", self.box, "--mode", "feature")
        self.assertEqual(set(j) >= {"lines", "points", "length", "filter_s", "total_s"}, True)
        self.assertAlmostEqual(j["length"], 12.0, places=4)  # the cube's 12 edges

    def test_analytic_areas(self):
        import math
        self.assertAlmostEqual(self.json_of("slice", self.box, "--plane", "0.5,0.5,0.31,0,0,1")["area"], 1.0, places=5)
        self.assertAlmostEqual(self.json_of("boundary", self.box)["area"], 6.0, places=5)
        clip = self.json_of("clip", self.box, "--plane", "0.25,0,0,1,0,0")
        self.assertAlmostEqual(clip["area"], 2 + 4 * 0.75, places=5)
        sphere = self.json_of("contour", self.box, "--field", "distance", "--values", "0.3")
        # 10 cells per axis: inscribed facets lose a few per cent of a sphere of radius 0.3
        self.assertAlmostEqual(sphere["area"] / (4 * math.pi * 0.09), 1.0, delta=0.04)
        same = self.json_of("contour", self.box, "--field", "distance", "--values", "0.3", "--index", "kd")
        self.assertEqual((same["triangles"], same["points"]), (sphere["triangles"], sphere["points"]))
        self.assertLess(same["cells_visited"], sphere["cells_visited"])

    def test_quality_histogram(self):
        j = self.json_of("quality", self.box, "--histogram", "--bins", "8")
        names = [m["name"] for m in j["metrics"]]
        self.assertIn("scaled_jacobian", names)
        for m in j["metrics"]:
            self.assertEqual(len(m["histogram"]["counts"]), 8)
            self.assertEqual(sum(m["histogram"]["counts"]), m["cells"])
        text = run("quality", self.box, "--histogram").stdout
        self.assertIn("#", text)

    def test_out_of_range_value_warns(self):
        r = run("contour", self.box, "--field", "gauss", "--values", "42", "--json")
        self.assertEqual(json.loads(r.stdout)["triangles"], 0)
        self.assertIn("warning", r.stderr)

    def test_missing_field_lists_fields(self):
        r = run("contour", self.box, "--field", "pressure", "--values", "1", check=False)
        self.assertEqual(r.returncode, 2)
        self.assertIn("gauss (point)", r.stderr)

    def test_bad_numbers_and_planes(self):
        for args in (("contour", self.box, "--field", "gauss", "--values", "0.1,x"),
                     ("slice", self.box, "--plane", "0,0,0,0,0,0"),
                     ("slice", self.box, "--plane", "1,2,3"),
                     ("threshold", self.box, "--field", "gauss", "--range", "1")):
            r = run(*args, check=False)
            self.assertEqual(r.returncode, 2, args)
            self.assertTrue(r.stderr.startswith("strata: "), r.stderr)


class BadInput(unittest.TestCase):
    def assert_clean_error(self, r, *needles):
        self.assertEqual(r.returncode, 2, r.stderr)
        lines = r.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, r.stderr)
        self.assertTrue(lines[0].startswith("strata: "), lines[0])
        for n in needles:
            self.assertIn(n, lines[0])

    def test_missing_file(self):
        self.assert_clean_error(run("info", work("does_not_exist.vtu"), check=False), "does_not_exist.vtu")

    def test_unknown_extension(self):
        path = work("mesh.xyz")
        open(path, "w").write("hello")
        self.assert_clean_error(run("info", path, check=False), "mesh.xyz")

    def test_truncated_vtu(self):
        src = work("trunc_src.vtu")
        run("generate", "box", "--n", "3", "-o", src)
        data = open(src, "rb").read()
        path = work("truncated.vtu")
        open(path, "wb").write(data[: len(data) * 2 // 3])
        self.assert_clean_error(run("info", path, check=False), "truncated.vtu")

    def test_wrong_magic(self):
        path = work("garbage.vtu")
        open(path, "wb").write(b"\x00\x01garbage" * 100)
        self.assert_clean_error(run("info", path, check=False), "garbage.vtu")


# One tetrahedron with what converted Exodus runs carry beside their fields: QA records as
# 33-character Int8 tuples and a String array in FieldData.
QA_VTU = """<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian">
<UnstructuredGrid>
<FieldData>
<DataArray type="Int8" Name="QA_Records" NumberOfComponents="33" NumberOfTuples="1" format="ascii">%s</DataArray>
<DataArray type="String" Name="note" NumberOfTuples="1" format="ascii">104 105 0</DataArray>
</FieldData>
<Piece NumberOfPoints="4" NumberOfCells="1">
<PointData><DataArray type="Float32" Name="T" format="ascii">1 2 3 4</DataArray></PointData>
<Points><DataArray type="Float32" NumberOfComponents="3" format="ascii">0 0 0 1 0 0 0 1 0 0 0 1</DataArray></Points>
<Cells>
<DataArray type="Int32" Name="connectivity" format="ascii">0 1 2 3</DataArray>
<DataArray type="Int32" Name="offsets" format="ascii">4</DataArray>
<DataArray type="UInt8" Name="types" format="ascii">10</DataArray>
</Cells>
</Piece>
</UnstructuredGrid>
</VTKFile>
""" % " ".join(["65"] * 33)


class MoreThanStrataDraws(unittest.TestCase):
    def test_arrays_strata_cannot_hold_are_listed_not_refused(self):
        path = work("qa.vtu")
        with open(path, "w") as fh:
            fh.write(QA_VTU)
        j = info(path)
        self.assertEqual([f["name"] for f in j["fields"]], ["T"])
        aside = {a["name"]: a for a in j["set_aside"]}
        self.assertEqual(sorted(aside), ["QA_Records", "note"])
        self.assertEqual(aside["QA_Records"]["components"], 33)
        self.assertEqual(aside["note"]["reason"], "text")
        self.assertIn("QA_Records", run("info", path).stdout)
        run("render", path, "--color-by", "T", "-o", work("qa.png"))
        r = run("render", path, "--color-by", "QA_Records", "-o", work("qa_records.png"), check=False)
        self.assertEqual(r.returncode, 2)
        self.assertIn("read past: QA_Records (global Int8 x 33", r.stderr)


if __name__ == "__main__":
    p = argparse.ArgumentParser()
    p.add_argument("--strata", required=True)
    p.add_argument("--workdir", required=True)
    ARGS, rest = p.parse_known_args()
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)
