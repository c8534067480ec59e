#!/usr/bin/python3
"""The field filters end to end: the calculator's vectors feed warp, and scene objects run
the same filters in a "pipeline" (Ascent's filter form), with errors naming the key path.

usage: field_filters_test.py --strata PATH --workdir DIR"""
import argparse, json, os, sys, unittest

import render_test
from render_test import run, work


def info(path):
    return json.loads(run("info", path, "--json").stdout)


class FieldFilters(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.box = work("box.vtu")
        run("generate", "box", "--shape", "hex", "--n", "4", "-o", cls.box)

    def test_a_vector_from_three_expressions_warps_the_box(self):
        d = work("d.vtu")
        run("calculator", self.box, "-e", "coordsX", "-e", "0", "-e", "-coordsZ / 2", "--result", "d", "-o", d)
        field = [f for f in info(d)["fields"] if f["name"] == "d"][0]
        self.assertEqual(field["components"], 3)
        warped = work("warped.vtu")
        run("warp", d, "--vector", "d", "--scale", "1", "-o", warped)
        self.assertEqual(info(warped)["bounds"], [0.0, 2.0, 0.0, 1.0, 0.0, 0.5])
        self.assertAlmostEqual(json.loads(run("boundary", warped, "--json").stdout)["area"], 2 * (2 + 1 + 0.5), places=5)

    def test_glyphs_point_along_the_vector_and_are_as_long_as_asked(self):
        d = work("up.vtu")
        run("calculator", self.box, "-e", "0", "-e", "0", "-e", "gauss", "--result", "up", "-o", d)
        one = work("one_arrow.vtp")
        # One arrow (at point 0, the corner (0, 0, 0)), of fixed length 0.5 along +z.
        j = json.loads(run("glyph", d, "--vector", "up", "--scale", "0.5", "--fixed-length", "--max", "1",
                           "-o", one, "--json").stdout)
        sides = 8
        self.assertEqual(j["triangles"], 3 * sides + 2 * (sides - 2))
        b = info(one)["bounds"]
        self.assertAlmostEqual(b[4], 0.0, places=6)
        self.assertAlmostEqual(b[5], 0.5, places=6)
        self.assertLessEqual(max(abs(v) for v in b[:4]), 0.05 + 1e-6)  # the tip's radius: 0.1 of the length
        names = [f["name"] for f in info(one)["fields"]]
        self.assertIn("gauss", names)  # arrows carry the point's values, to colour by
        many = json.loads(run("glyph", d, "--vector", "up", "--max", "40", "--json").stdout)
        self.assertLessEqual(many["triangles"], 40 * j["triangles"])
        self.assertGreater(many["triangles"], 20 * j["triangles"])

    def scene(self, name, pipeline, color_by):
        path = work(name)
        with open(path, "w") as fh:
            json.dump({"objects": [{"input": self.box, "pipeline": pipeline, "color_by": color_by}]}, fh)
        return path

    def test_scene_objects_run_a_pipeline(self):
        pipeline = [{"type": "composite_vector", "params": {"field1": "gauss", "field2": "gauss", "field3": "gauss",
                                                            "output_name": "g"}},
                    {"type": "warp", "params": {"field": "g", "scale": 0.5}},
                    {"type": "vector_magnitude", "params": {"field": "g", "output_name": "speed"}},
                    {"type": "recenter", "params": {"field": "speed", "association": "element"}}]
        arrows = [{"type": "composite_vector", "params": {"field1": "gauss", "field2": "distance",
                                                          "output_name": "g"}},
                  {"type": "glyph", "params": {"field": "g", "scale": 0.2, "count": 50}}]
        j = json.loads(run("render", self.scene("arrows.json", arrows, "gauss"), "-o", work("arrows.png"),
                           "--json").stdout)
        self.assertGreater(j["triangles"], 0)
        j = json.loads(run("render", self.scene("ok.json", pipeline, "speed"), "-o",
                           work("ok.png"), "--json").stdout)
        self.assertGreater(j["triangles"], 0)

    def test_pipeline_errors_name_the_key_path(self):
        bad = self.scene("bad.json", [{"type": "warp", "params": {"field": "gauss"}}], "gauss")
        r = run("render", bad, "-o", work("bad.png"), check=False)
        self.assertEqual(r.returncode, 2)
        self.assertIn("pipeline[0]", r.stderr)
        self.assertIn("'gauss' has 1 components", r.stderr)
        typo = self.scene("typo.json", [{"type": "wrap", "params": {}}], "gauss")
        r = run("render", typo, "-o", work("typo.png"), check=False)
        self.assertEqual(r.returncode, 2)
        self.assertIn("pipeline[0]/type: filter type 'wrap' is not supported", r.stderr)


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("--strata", required=True)
    parser.add_argument("--workdir", required=True)
    render_test.ARGS, rest = parser.parse_known_args()
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)
