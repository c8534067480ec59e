#!/usr/bin/python3
"""The promises docs/cli.md makes for every command: a usage error is one `strata: ` line on
stderr with exit code 2 (naming the nearest command or option for a misspelt one), --help
prints to stdout with exit code 0, warnings and notes follow --quiet and --verbose, outputs
are refused where the command cannot write their format, and --json keys agree.

usage: contract_test.py --strata PATH --workdir DIR"""
import argparse, json, os, shutil, subprocess, sys, unittest

ARGS = None
# Open MPI refuses root without these; --oversubscribe lets 2 ranks share fewer cores.
MPI_ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
COMMANDS = ["info", "generate", "convert", "contour", "slice", "boundary", "clip", "threshold", "shrink", "edges",
            "quality", "render", "partition"]


def run(*args, check=True, ranks=1):
    cmd = [ARGS.strata, *args]
    if ranks > 1:
        cmd = ["mpiexec", "-n", str(ranks), "--oversubscribe", "--timeout", "200"] + cmd
    # Under the sanitizers, ranks run without LeakSanitizer, as the MPI tests do
    # (tests/CMakeLists.txt says why: Open MPI's own allocations at exit).
    env = dict(MPI_ENV, ASAN_OPTIONS="detect_leaks=0") if ranks > 1 else MPI_ENV
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=240, env=env)
    if check and r.returncode != 0:
        raise AssertionError(f"strata {' '.join(args)} exited {r.returncode}: {r.stderr}")
    return r


def work(name):
    os.makedirs(ARGS.workdir, exist_ok=True)
    return os.path.join(ARGS.workdir, name)


def box():
    path = work("contract_box.vtu")
    if not os.path.exists(path):
        run("generate", "box", "--n", "4", "-o", path)
    return path


class Case(unittest.TestCase):
    def assert_usage_error(self, args, *needles):
        """Exit code 2 and exactly one stderr line, `strata: ...`, holding every needle."""
        r = run(*args, check=False)
        self.assertEqual(r.returncode, 2, (args, r.stderr))
        lines = r.stderr.splitlines()
        self.assertEqual(len(lines), 1, (args, r.stderr))
        self.assertTrue(lines[0].startswith("strata: "), (args, lines[0]))
        for n in needles:
            self.assertIn(n, lines[0], args)
        return lines[0]


class UsageErrors(Case):
    def test_misspelt_option_names_the_nearest(self):
        self.assert_usage_error(["contour", box(), "--value", "5"], "'--value'", "did you mean '--values'?")
        self.assert_usage_error(["render", box(), "-o", work("x.png"), "--sise", "8x8"], "did you mean '--size'?")
        self.assert_usage_error(["generate", "box", "--shap", "hex", "-o", work("x.vtu")], "did you mean '--shape'?")
        self.assert_usage_error(["info", box(), "--jsn"], "did you mean '--json'?")

    def test_misspelt_command_names_the_nearest(self):
        self.assert_usage_error(["rendr", box()], "unknown command 'rendr'; did you mean 'render'?")
        self.assert_usage_error(["generate", "boxx", "-o", work("x.vtu")], "did you mean 'box'?")
        self.assert_usage_error(["frobnicate"], "unknown command 'frobnicate'", "render")

    def test_every_parse_error_is_one_line_and_exit_2(self):
        for args in ([], ["generate"], ["info"], ["info", box(), "extra"], ["contour", box()],
                     ["generate", "box", "--shape", "cone", "-o", work("x.vtu")],
                     ["generate", "shell", "--mt", "0", "-o", work("x.vtu")],
                     ["generate", "box", "--n", "x", "-o", work("x.vtu")], ["--threads", "0", "info", box()],
                     ["render", box()], ["partition", box(), "-o", work("p.pvtu")],
                     ["info", box(), "--verbose", "--quiet"]):
            self.assert_usage_error(args)

    def test_a_global_option_error_is_not_the_commands(self):
        self.assert_usage_error(["--threads", "0", "info", box()], "strata: --threads: ")
        self.assert_usage_error(["info", box(), "--threads", "0"], "strata: --threads: ")

    def test_global_options_may_follow_the_command(self):
        for flag in (["--threads", "1"], ["--verbose"], ["--quiet"]):
            self.assertEqual(run("info", box(), *flag).returncode, 0, flag)
            self.assertEqual(run(*flag, "info", box()).returncode, 0, flag)

    def test_every_command_has_help_on_stdout(self):
        for cmd in [[]] + [[c] for c in COMMANDS] + [["generate", g] for g in ("shell", "box", "spheres")]:
            r = run(*cmd, "--help")
            self.assertIn("Usage", r.stdout, cmd)
            self.assertEqual(r.stderr, "", cmd)

    def test_missing_input_is_named_once(self):
        missing = work("missing.vtu")
        for args in (["info", missing], ["render", missing, "-o", work("m.png")], ["convert", missing, work("m.vtu")],
                     ["contour", missing, "--field", "gauss", "--values", "1"], ["slice", missing, "--plane", "0,0,0,0,0,1"],
                     ["boundary", missing], ["clip", missing, "--plane", "0,0,0,1,0,0"],
                     ["threshold", missing, "--field", "gauss", "--range", "0,1"], ["shrink", missing],
                     ["edges", missing], ["quality", missing], ["partition", missing, "-n", "2", "-o", work("m.pvtu")]):
            line = self.assert_usage_error(args, "strata: " + missing + ": ")
            self.assertEqual(line.count("missing.vtu"), 1, line)


class Outputs(Case):
    def test_render_refuses_what_it_cannot_write(self):
        for name in ("x.jpg", "x.jpeg", "x.tif", "x"):
            path = work(name)
            line = self.assert_usage_error(["render", box(), "-o", path], path)
            self.assertIn(".png", line)
            self.assertFalse(os.path.exists(path), name)
        self.assertIn("'.jpg'", self.assert_usage_error(["render", box(), "-o", work("x.jpg")]))
        run("render", box(), "--size", "32x24", "-o", work("upper.PNG"))
        with open(work("upper.PNG"), "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")


class JsonKeys(Case):
    """One name for each thing across commands: times end in _s (every command has total_s),
    counts are plural nouns holding integers (cells, points, triangles, lines, ...)."""

    def json_of(self, *args):
        r = run(*args, "--json")
        self.assertEqual(len(r.stdout.splitlines()), 1, args)
        return json.loads(r.stdout)

    def check_keys(self, j, args, path=""):
        for key, value in j.items():
            self.assertNotEqual(key, "seconds", (args, path))
            if key.endswith("_s"):
                self.assertIsInstance(value, (int, float), (args, path + key))
                self.assertGreaterEqual(value, 0, (args, path + key))
            if key in ("cells", "points", "triangles", "lines", "bytes", "parts", "cells_visited"):
                self.assertIsInstance(value, int, (args, path + key))
            if isinstance(value, dict):
                self.check_keys(value, args, path + key + ".")

    def test_every_command_agrees(self):
        b = box()
        commands = [
            ("generate", "box", "--n", "3", "-o", work("j_box.vtu")),
            ("generate", "shell", "--mt", "2", "--nr", "2", "-o", work("j_shell.vtu")),
            ("generate", "spheres", "--n", "3", "-o", work("j_spheres.vtu")),
            ("convert", b, work("j_conv.vtu")),
            ("convert", b, work("j_conv.pvtu"), "--pieces", "2"),
            ("contour", b, "--field", "distance", "--values", "0.3"),
            ("slice", b, "--plane", "0.5,0.5,0.5,0,0,1"),
            ("boundary", b),
            ("clip", b, "--plane", "0.5,0.5,0.5,1,0,0", "--cells", "-o", work("j_clip.vtu")),
            ("threshold", b, "--field", "gauss", "--range", "0.5,2"),
            ("shrink", b),
            ("edges", b),
            ("quality", b),
            ("render", b, "--size", "32x24", "-o", work("j.png")),
            ("partition", b, "-n", "2", "-o", work("j_parts.pvtu")),
        ]
        for args in commands:
            j = self.json_of(*args)
            self.check_keys(j, args)
            self.assertIn("total_s", j, args)
            if args[0] != "render":
                self.assertIn("cells", j, args)
                self.assertIn("points", j, args)

    def test_generate_and_convert_say_what_they_wrote(self):
        path = work("j_written.vtu")
        j = self.json_of("generate", "box", "--shape", "hex", "--n", "3", "-o", path)
        self.assertEqual((j["cells"], j["points"], j["bytes"]), (27, 64, os.path.getsize(path)))
        pvtu = work("j_written.pvtu")
        j = self.json_of("convert", path, pvtu, "--pieces", "3")
        self.assertEqual((j["cells"], j["points"]), (27, 64))
        pieces = os.path.join(work("j_written"))
        self.assertEqual(j["bytes"], os.path.getsize(pvtu) + sum(
            os.path.getsize(os.path.join(pieces, f)) for f in os.listdir(pieces)))

    def test_a_volume_output_counts_cells_not_triangles(self):
        j = self.json_of("clip", box(), "--plane", "0.5,0.5,0.5,1,0,0", "--cells")
        self.assertGreater(j["cells"], 0)
        self.assertNotIn("triangles", j)
        self.assertNotIn("area", j)


class Verbosity(Case):
    def test_quiet_silences_warnings(self):
        args = ["contour", box(), "--field", "gauss", "--values", "42"]
        self.assertIn("strata: warning: ", run(*args).stderr)
        self.assertEqual(run(*args, "--quiet").stderr, "")
        self.assertEqual(run("--quiet", *args).stderr, "")

    def test_quiet_keeps_errors(self):
        self.assert_usage_error(["--quiet", "contour", box(), "--field", "pressure", "--values", "1"], "pressure")

    @unittest.skipUnless(shutil.which("mpiexec"), "no mpiexec")
    def test_cost_model_choice_is_a_note_for_verbose(self):
        args = ["render", box(), "--size", "64x48", "-o", work("ranks.png")]
        self.assertEqual(run(*args, ranks=2).stderr, "")
        r = run(*args, "--verbose", ranks=2)
        self.assertIn("2 ranks: ", r.stderr)
        self.assertIn("predicted", r.stderr)
        self.assertNotIn("strata:", r.stderr)
        self.assertEqual(run(*args, "--quiet", "--json", ranks=2).stderr, "")


DOCS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "docs")


def json_samples(md_path):
    """Each ```json block of a page with the ```sh block before it, when that block's last
    command prints JSON: (the commands before, the --json command, the sample)."""
    import re
    text = open(md_path).read()
    blocks = [(m.group(1), m.group(2)) for m in re.finditer(r"^```(\w+)\n(.*?)^```", text, re.S | re.M)]
    for (lang, code), (next_lang, sample) in zip(blocks, blocks[1:]):
        lines = code.strip().splitlines()
        if lang == "sh" and next_lang == "json" and lines[-1].endswith("--json"):
            yield "\n".join(lines[:-1]), lines[-1], json.loads(sample)


class DocSamples(Case):
    def assert_like(self, got, want, where="$"):
        """The same keys, list lengths, strings and integers; floats to the digits shown."""
        if isinstance(want, dict):
            self.assertIsInstance(got, dict, where)
            self.assertEqual(sorted(got), sorted(want), where)
            for k in want:
                self.assert_like(got[k], want[k], f"{where}.{k}")
        elif isinstance(want, list):
            self.assertIsInstance(got, list, where)
            self.assertEqual(len(got), len(want), where)
            for i, (g, w) in enumerate(zip(got, want)):
                self.assert_like(g, w, f"{where}[{i}]")
        elif isinstance(want, float) or isinstance(got, float):
            self.assertAlmostEqual(got, want, delta=1e-9 + 1e-5 * abs(want), msg=where)
        else:
            self.assertEqual(got, want, where)

    def test_cli_md_json_samples_are_the_output(self):
        import tempfile
        samples = list(json_samples(os.path.join(DOCS, "cli.md")))
        self.assertGreaterEqual(len(samples), 1)
        env = dict(os.environ, PATH=os.path.dirname(os.path.abspath(ARGS.strata)) + os.pathsep + os.environ["PATH"])
        for before, command, sample in samples:
            with tempfile.TemporaryDirectory() as tmp:
                subprocess.run(["bash", "-e", "-c", before], cwd=tmp, env=env, check=True, capture_output=True)
                r = subprocess.run(["bash", "-e", "-c", command], cwd=tmp, env=env, check=True, capture_output=True,
                                   text=True)
                self.assert_like(json.loads(r.stdout), sample, command)


if __name__ == "__main__":
    p = argparse.ArgumentParser()
    p.add_argument("--strata", required=True)
    p.add_argument("--workdir", required=True)
    ARGS, rest = p.parse_known_args()
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)
