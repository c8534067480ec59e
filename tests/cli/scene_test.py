#!/usr/bin/python3
"""End-to-end tests of `strata render SCENE.json` and the drawing modes from the command line.

usage: scene_test.py --strata PATH --workdir DIR"""
import argparse, json, os, sys, unittest

import render_test
from render_test import covered, png_pixels, run, work

BACKGROUND = (82, 87, 110)


def write_scene(name, scene):
    path = work(name)
    with open(path, "w") as fh:
        json.dump(scene, fh)
    return path


class Scene(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.box = work("box.vtu")
        run("generate", "box", "--shape", "tet", "--n", "8", "-o", cls.box)

    def test_scene_file_draws_what_the_same_flags_draw(self):
        flags = work("flags.png")
        run("render", self.box, "--contour", "gauss=0.5", "--slice", "0.5,0.5,0.5,0,0,1", "--color-by", "distance",
            "--colormap", "cool-warm", "--azimuth", "30", "--elevation", "20", "--size", "96x72",
            "--background", "#000000", "-o", flags)
        scene = write_scene("same.json", {
            "size": [96, 72], "background": "#000000", "camera": {"azimuth": 30, "elevation": 20},
            "objects": [
                {"input": "box.vtu", "contour": {"field": "gauss", "values": [0.5]}, "color_by": "distance",
                 "colormap": "cool-warm"},
                {"input": "box.vtu", "slice": [[0.5, 0.5, 0.5, 0, 0, 1]], "color_by": "distance",
                 "colormap": "cool-warm"}]})
        from_file = work("file.png")
        j = json.loads(run("render", scene, "-o", from_file, "--json").stdout)
        self.assertGreater(j["triangles"], 0)
        self.assertEqual(png_pixels(flags), png_pixels(from_file))

    def test_scene_errors_name_file_and_key_path(self):
        cases = [
            ({"objects": [{"input": "box.vtu", "opacty": 0.5}]}, "objects[0].opacty: unknown key"),
            ({"objects": [{"input": "box.vtu", "contour": {"field": "gauss", "values": "0.5"}}]},
             "objects[0].contour.values: expected an array, got a string"),
            ({"objects": [{"input": "box.vtu", "color_by": "nosuch"}]}, "objects[0]: color_by: no field 'nosuch'"),
            ({"objects": [{"input": "missing.vtu"}]}, "missing.vtu"),
        ]
        for k, (scene, needle) in enumerate(cases):
            path = write_scene(f"bad{k}.json", scene)
            r = run("render", path, "-o", work("bad.png"), check=False)
            self.assertEqual(r.returncode, 2, (scene, r.stderr))
            self.assertIn(f"bad{k}.json", r.stderr)
            self.assertIn(needle, r.stderr)
        path = work("syntax.json")
        with open(path, "w") as fh:
            fh.write('{\n "objects": [\n  {"input": "box.vtu",,}\n ]\n}\n')
        r = run("render", path, "-o", work("bad.png"), check=False)
        self.assertEqual(r.returncode, 2)
        self.assertIn("line 3", r.stderr)
        ok = write_scene("ok.json", {"objects": [{"input": "box.vtu"}]})
        r = run("render", ok, "--contour", "gauss=0.5", "-o", work("bad.png"), check=False)
        self.assertEqual(r.returncode, 2)
        self.assertIn("--contour belongs in the scene", r.stderr)

    def test_modes_from_the_command_line(self):
        def draw(*extra):
            out = work("mode.png")
            j = json.loads(run("render", self.box, "--size", "80x60", *extra, "-o", out, "--json").stdout)
            return j, covered(png_pixels(out)[2], BACKGROUND)

        surface, full = draw()
        shrunk, shrunk_px = draw("--shrink", "0.5")
        self.assertEqual(shrunk["triangles"], 8 * 8 * 8 * 5 * 4)  # every face of every tetrahedron
        self.assertLess(shrunk_px, full)  # gaps between the elements
        edges, _ = draw("--element-edges")
        self.assertGreater(edges["lines"], 8 * 8 * 8 * 5)
        _, clipped_px = draw("--clip", "0.5,0.5,0.5,1,0,0")
        self.assertLess(clipped_px, full)
        _, element_px = draw("--clip", "0.5,0.5,0.5,1,0,0", "--clip-mode", "element", "--clip-inside-out")
        self.assertGreater(element_px, 0)
        self.assertLess(element_px, full)  # the other half, whole cells
        r = run("render", self.box, "--partition", "partition", "-o", work("bad.png"), check=False)
        self.assertEqual(r.returncode, 2)
        self.assertIn("--partition: no cell field 'partition'", r.stderr)
        raw = work("mode.raw")
        culled, _ = draw("--cull-back-faces", "--rgba", raw)
        self.assertEqual(os.path.getsize(raw), 80 * 60 * 4)
        self.assertEqual(culled["triangles"], surface["triangles"])
        self.assertLess(culled["binned"], surface["binned"])  # the far side is skipped
        r = run("render", self.box, "--shrink", "1.5", "-o", work("bad.png"), check=False)
        self.assertIn("--shrink", r.stderr)
        r = run("render", self.box, "--shrink", "0.5", "--edges", "-o", work("bad.png"), check=False)
        self.assertIn("exclude each other", r.stderr)


if __name__ == "__main__":
    p = argparse.ArgumentParser()
    p.add_argument("--strata", required=True)
    p.add_argument("--workdir", required=True)
    render_test.ARGS, rest = p.parse_known_args()
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)
