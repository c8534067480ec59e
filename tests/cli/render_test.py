#!/usr/bin/python3
"""End-to-end tests of `strata render`: image size, JSON report, depth dump, exit codes.

usage: render_test.py --strata PATH --workdir DIR"""
import argparse, json, os, struct, subprocess, sys, unittest, zlib

ARGS = None


def run(*args, check=True):
    r = subprocess.run([ARGS.strata, *args], capture_output=True, text=True, timeout=300)
    if check and r.returncode != 0:
        raise AssertionError(f"strata {' '.join(args)} exited {r.returncode}: {r.stderr}")
    return r


def work(name):
    os.makedirs(ARGS.workdir, exist_ok=True)
    return os.path.join(ARGS.workdir, name)


def png_pixels(path):
    """(width, height, rows of RGBA bytes) of an 8-bit RGBA PNG, decoded with zlib only."""
    with open(path, "rb") as fh:
        data = fh.read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    pos, idat, width, height = 8, b"", 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, color = struct.unpack(">IIBB", body[:10])
            assert (depth, color) == (8, 6), "expected 8-bit RGBA"
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * 4
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - 4] if i >= 4 else 0
            b = prev[i]
            c = prev[i - 4] if i >= 4 else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return width, height, rows


def covered(rows, background):
    bg = bytes(background) + b"\xff"
    return sum(1 for row in rows for i in range(0, len(row), 4) if row[i:i + 4] != bg)


class Render(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.box = work("render_box.vtu")
        cls.shell = work("render_shell.vtu")
        run("generate", "box", "--shape", "hex", "--n", "6", "-o", cls.box)
        run("generate", "shell", "--mt", "4", "--nr", "2", "-o", cls.shell)

    def test_help(self):
        self.assertIn("--camera-position", run("render", "--help").stdout)

    def test_image_size_and_json(self):
        out = work("box.png")
        r = run("render", self.box, "--size", "96x64", "--color-by", "gauss", "-o", out, "--json")
        j = json.loads(r.stdout)
        for key in ("triangles", "render_s", "total_s"):
            self.assertIn(key, j)
        self.assertEqual(j["triangles"], 6 * 6 * 6 * 2)  # the boundary's quads, split
        w, h, rows = png_pixels(out)
        self.assertEqual((w, h), (96, 64))
        self.assertGreater(covered(rows, (82, 87, 110)), 0.1 * w * h)

    def test_face_on_surface_shows_the_maps_end_colours(self):
        # A slice facing the camera, its range set above (then below) every value: each pixel
        # shows viridis' minimum (then maximum), exactly as the scalar bar does, within 2 levels.
        for rng, want in (("10,11", (68, 1, 84)), ("-11,-10", (253, 231, 37))):
            out = work("face_on.png")
            run("render", self.box, "--slice", "0.5,0.5,0.5,0,0,1", "--color-by", "gauss", "--range", rng,
                "--size", "64x48", "-o", out)
            w, h, rows = png_pixels(out)
            got = tuple(rows[h // 2][4 * (w // 2):4 * (w // 2) + 3])
            for g, e in zip(got, want):
                self.assertLessEqual(abs(g - e), 2, f"range {rng}: {got} is not {want}")
        # Lighting is a choice: specular adds white, --no-lighting shows the colour unlit.
        out = work("face_on_shiny.png")
        run("render", self.box, "--slice", "0.5,0.5,0.5,0,0,1", "--color-by", "gauss", "--range", "10,11",
            "--specular", "0.2", "--size", "64x48", "-o", out)
        w, h, rows = png_pixels(out)
        self.assertEqual(tuple(rows[h // 2][4 * (w // 2):4 * (w // 2) + 3]), (68 + 51, 1 + 51, 84 + 51))
        r = run("render", self.box, "--specular", "3", "-o", work("x.png"), check=False)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("--specular", r.stderr)

    def test_paraview_preset_names_and_css_colours(self):
        def centre(*flags):
            out = work("names.png")
            run("render", self.box, "--slice", "0.5,0.5,0.5,0,0,1", "--size", "32x24", "-o", out, *flags)
            w, h, rows = png_pixels(out)
            return tuple(rows[h // 2][4 * (w // 2):4 * (w // 2) + 3])
        # X Ray runs white to black; below its range a face-on slice is white.
        self.assertEqual(centre("--color-by", "gauss", "--colormap", "X Ray", "--range", "10,11"), (255, 255, 255))
        self.assertEqual(centre("--color-by", "gauss", "--colormap", "black-body radiation", "--range", "10,11"),
                         (0, 0, 0))
        self.assertEqual(centre("--color", "steelblue"), (70, 130, 180))
        self.assertEqual(centre("--color", "#ff8000"), (255, 128, 0))
        for flag, bad, near in (("--color", "stelblue", "steelblue"), ("--colormap", "Cool to Warn", "Cool to Warm")):
            r = run("render", self.box, "--color-by", "gauss", flag, bad, "-o", work("x.png"), check=False)
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn(f"did you mean '{near}'", r.stderr)

    def test_per_object_colouring_flags(self):
        def centre(*flags):
            out = work("per_object.png")
            run("render", self.box, "--slice", "0.5,0.5,0.5,0,0,1", "--size", "32x24", "-o", out, *flags)
            w, h, rows = png_pixels(out)
            return tuple(rows[h // 2][4 * (w // 2):4 * (w // 2) + 3])
        # The slice alone coloured (the shared colouring is none: white).
        self.assertEqual(centre(), (255, 255, 255))
        self.assertEqual(centre("--color-by-slice", "gauss", "--range", "10,11"), (68, 1, 84))
        self.assertEqual(centre("--color-by-slice", "gauss", "--colormap-slice", "X Ray", "--range", "10,11"),
                         (255, 255, 255))
        # Over the shared --color-by: the slice's own map wins.
        self.assertEqual(centre("--color-by", "gauss", "--colormap-slice", "Black-Body Radiation", "--range", "10,11"),
                         (0, 0, 0))
        # A contour coloured by another field, with a bar for each field shown.
        run("render", self.box, "--boundary", "--color-by-boundary", "gauss", "--contour", "gauss=0.5",
            "--color-by-contour", "distance", "--clip", "0.5,0.5,0.5,-1,0,0", "--scalar-bar", "--size", "200x150",
            "-o", work("two_fields.png"))
        r = run("render", self.box, "--contour", "gauss=0.5", "--color-by-contour", "nosuch", "-o", work("x.png"),
                check=False)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("nosuch", r.stderr)

    def test_background_is_exact_and_corners_empty(self):
        out = work("shell.png")
        run("render", self.shell, "--size", "80x60", "--background", "#102030", "-o", out)
        w, h, rows = png_pixels(out)
        self.assertEqual(rows[0][:4], bytes((16, 32, 48, 255)))
        n = covered(rows, (16, 32, 48))
        self.assertGreater(n, 0.1 * w * h)
        self.assertLess(n, 0.8 * w * h)

    def test_filters_camera_and_depth(self):
        out, depth = work("mix.png"), work("mix.raw")
        r = run("render", self.box, "--contour", "gauss=0.3,0.6", "--slice", "0.5,0.5,0.5,0,0,1", "--color-by",
                "distance", "--colormap", "cool-warm", "--edges", "--azimuth", "30", "--elevation", "20", "--zoom",
                "1.5", "--size", "64x48", "--depth", depth, "-o", out, "--json")
        j = json.loads(r.stdout)
        self.assertGreater(j["triangles"], 0)
        self.assertAlmostEqual(j["camera"]["view_angle"], 20.0)
        self.assertEqual(os.path.getsize(depth), 64 * 48 * 4)
        with open(depth, "rb") as fh:
            values = struct.unpack(f"<{64 * 48}f", fh.read())
        self.assertEqual(values[0], 1.0)
        self.assertLess(min(values), 1.0)
        explicit = run("render", self.box, "--camera-position", "2,-1.5,1.8", "--focal-point", "0.5,0.5,0.5",
                       "--view-up", "0,0,1", "--view-angle", "35", "--size", "64x48", "-o", out, "--json")
        cam = json.loads(explicit.stdout)["camera"]
        self.assertEqual(cam["position"], [2.0, -1.5, 1.8])
        self.assertEqual(cam["view_angle"], 35.0)

    def test_opacity_blends_the_surfaces_over_the_background(self):
        opaque, half = work("opaque.png"), work("half.png")
        base = ["render", self.box, "--contour", "gauss=0.3,0.6", "--slice", "0.5,0.5,0.5,0,0,1", "--size", "64x48",
                "--background", "#000000"]
        r = json.loads(run(*base, "-o", opaque, "--json").stdout)
        self.assertEqual(r["transparent_fragments"], 0)
        t = json.loads(run(*base, "--opacity", "0.5", "-o", half, "--json").stdout)
        self.assertGreater(t["transparent_fragments"], 0)
        self.assertEqual(t["triangles"], r["triangles"])
        _, _, a = png_pixels(opaque)
        _, _, b = png_pixels(half)
        # The same pixels are covered (the surfaces are lit, so never black), differently.
        self.assertEqual(covered(a, (0, 0, 0)), covered(b, (0, 0, 0)))
        self.assertGreater(covered(a, (0, 0, 0)), 0.1 * 64 * 48)
        self.assertNotEqual(a, b)
        for bad in ("0", "1.5", "-1", "nan"):
            r = run(*base, "--opacity", bad, "-o", work("bad.png"), check=False)
            self.assertEqual(r.returncode, 2, (bad, r.stderr))
            self.assertIn("--opacity", r.stderr)
        # Slices have their own opacity: with only the slice transparent, fragments appear.
        s = json.loads(run(*base, "--slice-opacity", "0.5", "-o", half, "--json").stdout)
        self.assertGreater(s["transparent_fragments"], 0)
        r = run(*base, "--slice-opacity", "2", "-o", work("bad.png"), check=False)
        self.assertIn("--slice-opacity", r.stderr)

    def test_texture_slice_matches_geometric_slice(self):
        camera = ["--camera-position", "1.9,-1.2,2.1", "--focal-point", "0.5,0.5,0.5", "--view-up", "0,0,1"]
        common = ["--color-by", "gauss", "--size", "96x80", "--range", "0,1.1", *camera]
        geo, tex = work("slice_geo.png"), work("slice_tex.png")
        run("render", self.box, "--slice", "0.5,0.5,0.4,0.2,0.1,1", *common, "-o", geo)
        r = run("render", self.box, "--texture-slice", "0.5,0.5,0.4,0.2,0.1,1", *common, "-o", tex, "--json")
        self.assertEqual(json.loads(r.stdout)["triangles"], 2)  # the plane cuts the box in a quad: no geometry extracted
        _, _, a = png_pixels(geo)
        _, _, b = png_pixels(tex)
        bg = (82, 87, 110)
        na, nb = covered(a, bg), covered(b, bg)
        self.assertGreater(na, 1000)
        self.assertLess(abs(na - nb), 0.02 * na)
        diffs = [abs(x - y) for ra, rb in zip(a, b) for x, y in zip(ra, rb)]
        self.assertLess(sum(diffs) / len(diffs), 2.0)  # mean over all channels, in 1/255
        # Several planes, and the shell (its file is a wedge mesh: located by the bin grid).
        run("render", self.shell, "--texture-slice", "0,0,0,0,0,1", "--texture-slice", "0,0,0,1,0,0",
            "--color-by", "temperature", "--size", "64x64", "-o", work("shell_tex.png"))

    def test_texture_slice_rejects_bad_input(self):
        spheres = work("render_spheres.vtu")
        run("generate", "spheres", "--n", "3", "-o", spheres)
        cases = [
            (self.box, ["--texture-slice", "0.5,0.5,0.5,0,0,1"], "--color-by"),
            (self.box, ["--texture-slice", "1,2,3", "--color-by", "gauss"], "--texture-slice"),
            (self.box, ["--texture-slice", "0,0,0,0,0,0", "--color-by", "gauss"], "zero normal"),
            (spheres, ["--texture-slice", "0.5,0.5,0.5,0,0,1", "--color-by", "material"], "not a point field"),
        ]
        for mesh, extra, needle in cases:
            r = run("render", mesh, "-o", work("bad.png"), "--size", "16x16", *extra, check=False)
            self.assertEqual(r.returncode, 2, (extra, r.stderr))
            self.assertIn(needle, r.stderr, extra)

    def test_bad_options_exit_2_naming_the_option(self):
        cases = [
            (["--size", "0x5"], "--size"),
            (["--size", "big"], "--size"),
            (["--background", "#12"], "--background"),
            (["--contour", "gauss"], "--contour"),
            (["--slice", "1,2,3"], "--slice"),
            (["--colormap", "nosuch"], "nosuch"),
            (["--colormap", work("missing.json")], "missing.json"),
            (["--color-by", "nosuch"], "--color-by"),
            (["--camera-position", "1,2,3"], "--focal-point"),
            (["--camera-position", "1,2", "--focal-point", "0,0,0"], "--camera-position"),
            (["--camera-position", "0,0,5", "--focal-point", "0,0,0", "--view-up", "0,0,1"], "--view-up"),
            (["--zoom", "0"], "--zoom"),
            (["--view-angle", "190"], "--view-angle"),
        ]
        for extra, needle in cases:
            size = [] if "--size" in extra else ["--size", "16x16"]
            r = run("render", self.box, "-o", work("bad.png"), *size, *extra, check=False)
            self.assertEqual(r.returncode, 2, (extra, r.stderr))
            self.assertIn(needle, r.stderr, extra)
        r = run("render", work("nonexistent.vtu"), "-o", work("bad.png"), check=False)
        self.assertEqual(r.returncode, 2)

    def test_annotations(self):
        plain, bar = work("plain.png"), work("bar.png")
        common = ["render", self.box, "--color-by", "gauss", "--size", "160x120"]
        run(*common, "-o", plain)
        _, _, plain_rows = png_pixels(plain)
        background = (82, 87, 110)
        n_plain = covered(plain_rows, background)
        # Without annotations nothing changes: the same pixels, bit for bit, so the same count.
        run(*common, "-o", bar)
        self.assertEqual(png_pixels(bar)[2], plain_rows)
        self.assertEqual(covered(png_pixels(bar)[2], background), n_plain)
        # With the bar, only more pixels differ from the background, all in the right half
        # (at 160x120 the text's least size, 12 px, and the range labels take that much).
        run(*common, "--scalar-bar", "--scalar-bar-title", "Gauss", "-o", bar)
        w, h, rows = png_pixels(bar)
        self.assertGreater(covered(rows, background), n_plain + 200)
        for y in range(h):
            for x in range(0, w // 2):
                self.assertEqual(rows[y][4 * x:4 * x + 4], plain_rows[y][4 * x:4 * x + 4], (x, y))
        # The triad changes only the bottom-left corner; the box adds lines.
        triad = work("triad.png")
        run(*common, "--axes", "-o", triad)
        _, _, trows = png_pixels(triad)
        changed = [(x, y) for y in range(h) for x in range(w) if trows[y][4 * x:4 * x + 4] != plain_rows[y][4 * x:4 * x + 4]]
        self.assertGreater(len(changed), 30)
        self.assertTrue(all(x < w // 2 and y > h // 2 for x, y in changed))
        box = work("bbox.png")
        run(*common, "--bounding-box", "--azimuth", "30", "--elevation", "20", "-o", box)
        run(*common, "--azimuth", "30", "--elevation", "20", "-o", plain)
        def white(path):
            return sum(1 for row in png_pixels(path)[2] for i in range(0, len(row), 4) if row[i:i + 4] == b"\xff" * 4)
        self.assertEqual(white(plain), 0)
        self.assertGreater(white(box), 100)
        # --scalar-bar without --color-by, and the title without the bar, are clear errors.
        for extra, needle in ((["--scalar-bar"], "--color-by"), (["--scalar-bar-title", "T"], "--scalar-bar")):
            r = run("render", self.box, "--size", "16x16", "-o", work("bad.png"), *extra, check=False)
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn(needle, r.stderr)


if __name__ == "__main__":
    p = argparse.ArgumentParser()
    p.add_argument("--strata", required=True)
    p.add_argument("--workdir", required=True)
    ARGS, rest = p.parse_known_args()
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)
