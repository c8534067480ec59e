#!/usr/bin/python3
"""`strata render` and `strata partition` under mpiexec: the same image from 1 to 5 ranks,
every compositing strategy and sort-middle; transparency across ranks; faults that reach
every rank; empty ranks; 50 frames in a row.

usage: parallel_render_test.py --strata PATH --workdir DIR"""
import argparse, json, os, subprocess, sys, time, unittest

ARGS = None
# Open MPI refuses root without these; --oversubscribe lets 5 ranks share 2 cores.
# (Under the sanitizers CTest also turns LeakSanitizer off for these runs: tests/CMakeLists.txt.)
MPI_ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
SIZE = "240x180"


def run(*args, ranks=1, check=True, timeout=240):
    cmd = [ARGS.strata, *args]
    if ranks > 1:
        cmd = ["mpiexec", "-n", str(ranks), "--oversubscribe", "--timeout", str(timeout - 20)] + cmd
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=MPI_ENV)
    if check and r.returncode != 0:
        raise AssertionError(f"{' '.join(cmd)} exited {r.returncode}: {r.stderr}")
    return r


def work(name):
    os.makedirs(ARGS.workdir, exist_ok=True)
    return os.path.join(ARGS.workdir, name)


def rgba(path):
    with open(path, "rb") as fh:
        return fh.read()


def differing(a, b):
    """Pixels (RGBA8) that differ, and the largest channel difference."""
    assert len(a) == len(b)
    n, worst = 0, 0
    for i in range(0, len(a), 4):
        if a[i:i + 4] != b[i:i + 4]:
            n += 1
            worst = max(worst, max(abs(a[i + c] - b[i + c]) for c in range(4)))
    return n, worst


class ParallelRender(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tets = work("tets.vtu")
        cls.hexes = work("hexes.vtu")
        cls.shell = work("shell.vtu")
        run("generate", "box", "--shape", "tet", "--n", "12", "--jitter", "0.2", "-o", cls.tets)
        run("generate", "box", "--shape", "hex", "--n", "10", "-o", cls.hexes)
        run("generate", "shell", "--mt", "8", "--nr", "4", "-o", cls.shell)

    def render(self, name, *args, ranks=1):
        out = work(f"{name}_{ranks}.rgba")
        run("render", *args, "--size", SIZE, "--rgba", out, "-o", work(f"{name}_{ranks}.png"), ranks=ranks)
        return rgba(out)

    def assert_same_from_every_rank_count(self, name, *args, modes=("--mode=sort-last",), counts=(2, 3, 4, 5)):
        one = self.render(name, *args)
        self.assertGreater(differing(one, bytes(len(one)))[0], 0)
        for ranks in counts:
            for mode in modes:
                with self.subTest(ranks=ranks, mode=mode):
                    got = self.render(name + mode.replace("-", "_").replace("=", "_"), *args, mode, ranks=ranks)
                    n, worst = differing(one, got)
                    self.assertEqual(n, 0, f"{n} pixels differ (by up to {worst}) at {ranks} ranks, {mode}")

    def test_opaque_boundary_contour_slice_identical_at_1_to_5_ranks(self):
        self.assert_same_from_every_rank_count(
            "opaque", self.tets, "--boundary", "--contour", "gauss=0.3,0.6", "--slice", "0.5,0.5,0.5,1,0.2,0",
            "--color-by", "distance", "--azimuth", "30", "--elevation", "20",
            modes=("--mode=sort-last", "--mode=sort-middle"))

    def test_every_compositing_strategy_gives_the_same_image(self):
        args = (self.hexes, "--contour", "gauss=0.5", "--color-by", "distance", "--edges", "--elevation", "30")
        self.assert_same_from_every_rank_count(
            "strategies", *args, counts=(3, 4),
            modes=("--composite=direct-send", "--composite=binary-swap", "--composite=radix-k", "--mode=sort-middle"))

    def test_shell_partitioned_by_its_structure(self):
        self.assert_same_from_every_rank_count("shell", self.shell, "--contour", "temperature=0.5",
                                               "--color-by", "temperature", counts=(2, 5))

    def test_transparent_across_ranks_within_tolerance(self):
        # Nested isosurfaces at opacity 0.4 over an opaque slice: every rank's partition is
        # non-convex (METIS), so layers interleave across ranks in depth.
        args = (self.tets, "--contour", "gauss=0.2,0.45,0.7", "--opacity", "0.4", "--slice", "0.5,0.5,0.5,0,0,1",
                "--color-by", "distance", "--azimuth", "20")
        one = self.render("transparent", *args)
        for ranks in (2, 3, 5):
            for mode in ("--mode=sort-last", "--mode=sort-middle"):
                with self.subTest(ranks=ranks, mode=mode):
                    got = self.render("transparent" + mode[7:], *args, mode, ranks=ranks)
                    n, worst = differing(one, got)
                    # Stated tolerance: at most 0.1 % of pixels, by at most 2 levels (ties in
                    # depth between triangles of different ranks may order differently).
                    self.assertLessEqual(n, len(one) // 4 // 1000, f"{n} pixels differ at {ranks} ranks {mode}")
                    self.assertLessEqual(worst, 2)

    def test_supersampled_frames_are_composited_before_they_are_resolved(self):
        self.assert_same_from_every_rank_count(
            "ssaa", self.tets, "--contour", "gauss=0.3,0.6", "--opacity", "0.5", "--slice", "0.5,0.5,0.5,0,0,1",
            "--color-by", "distance", "--ssaa", counts=(3,), modes=("--mode=sort-last", "--mode=sort-middle"))

    def test_partition_command_and_pvtu_pieces_per_rank(self):
        out = work("parts/tets.pvtu")
        os.makedirs(os.path.dirname(out), exist_ok=True)
        r = json.loads(run("partition", self.tets, "-n", "3", "-o", out, "--json").stdout)
        self.assertEqual(r["parts"], 3)
        self.assertLessEqual(r["imbalance"], 1.05)
        self.assertEqual(sum(r["cells_per_part"]), r["cells"])
        self.assertEqual(r["cells"], 12 ** 3 * 5)
        args = ("--boundary", "--contour", "gauss=0.4", "--color-by", "gauss", "--elevation", "-40")
        one = self.render("pvtu_serial", self.tets, *args)
        for ranks in (1, 3):
            got = self.render("pvtu", out, *args, ranks=ranks)
            self.assertEqual(differing(one, got)[0], 0, f"{ranks} ranks reading the pieces")
        # Repartitioned across 4 ranks with PT-Scotch (the pieces migrate): the same image.
        # Without the partitioners every rank refuses, naming the method and the option.
        if ARGS.partitioners == "ON":
            got = self.render("pvtu_scotch", out, *args, "--partition-method", "scotch", ranks=4)
            self.assertEqual(differing(one, got)[0], 0, "4 ranks after PT-Scotch")
        else:
            r = run("render", out, *args, "--partition-method", "scotch", "-o", work("scotch.png"), ranks=4,
                    check=False)
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn("method 'scotch' needs PT-Scotch", r.stderr)
            self.assertIn("STRATA_PARTITIONERS=ON", r.stderr)
        # Surfaces coloured by the pieces' PartitionId: the same at 3 ranks as on one, and
        # not the plain (white) surface.
        colours = self.render("partition_colours", out, "--partition", "PartitionId")
        self.assertEqual(differing(colours, self.render("partition_colours", out, "--partition", "PartitionId",
                                                        ranks=3))[0], 0)
        self.assertGreater(differing(colours, self.render("plain", out))[0], len(colours) // 4 // 20)

    def test_json_reports_the_choice_and_compositing_times(self):
        r = run("render", self.tets, "--contour", "gauss=0.5", "--size", SIZE, "-o", work("json.png"), "--json",
                ranks=2)
        j = json.loads(r.stdout)
        self.assertEqual(j["ranks"], 2)
        self.assertIn(j["parallel"]["mode"], ("sort-last", "sort-middle"))
        self.assertIn("predicted", j["parallel"]["reason"])
        self.assertGreaterEqual(j["parallel"]["composite_s"], 0)

    def test_empty_ranks_take_part(self):
        tiny = work("tiny.vtu")
        run("generate", "box", "--shape", "hex", "--n", "1", "-o", tiny)  # one cell, five ranks
        one = self.render("tiny", tiny, "--color-by", "gauss")
        for mode in ("--mode=sort-last", "--mode=sort-middle"):
            got = self.render("tiny" + mode[7:], tiny, "--color-by", "gauss", mode, ranks=5)
            self.assertEqual(differing(one, got)[0], 0, mode)

    def test_fifty_frames_at_three_ranks(self):
        out = work("fifty.rgba")
        start = time.monotonic()
        r = run("render", self.tets, "--contour", "gauss=0.5", "--size", SIZE, "--frames", "50", "--rgba", out,
                "-o", work("fifty.png"), "--json", ranks=3, timeout=200)
        self.assertLess(time.monotonic() - start, 180)
        one = self.render("fifty_serial", self.tets, "--contour", "gauss=0.5")
        self.assertEqual(differing(one, rgba(out))[0], 0)
        self.assertGreater(json.loads(r.stdout)["render_s"], 0)

    def expect_fault_everywhere(self, args, message, ranks=3):
        start = time.monotonic()
        r = run(*args, ranks=ranks, check=False, timeout=120)
        self.assertLess(time.monotonic() - start, 100, "not within a bounded time")
        self.assertNotEqual(r.returncode, 0)
        # Every rank says it.
        self.assertGreaterEqual(r.stderr.count(message), ranks, r.stderr)

    def test_unreadable_piece_on_a_non_root_rank_reaches_every_rank(self):
        out = work("broken/tets.pvtu")
        os.makedirs(os.path.dirname(out), exist_ok=True)
        run("partition", self.tets, "-n", "3", "-o", out)
        os.remove(os.path.join(os.path.dirname(out), "tets", "tets_2.vtu"))
        self.expect_fault_everywhere(("render", out, "-o", work("broken.png")), "tets_2.vtu")

    def test_field_missing_on_one_rank_reaches_every_rank(self):
        out = work("nofield/tets.pvtu")
        os.makedirs(os.path.dirname(out), exist_ok=True)
        run("partition", self.tets, "-n", "3", "-o", out)
        piece = os.path.join(os.path.dirname(out), "tets", "tets_1.vtu")
        with open(piece, "rb") as fh:
            data = fh.read()
        with open(piece, "wb") as fh:
            fh.write(data.replace(b'Name="gauss"', b'Name="other"', 1))
        self.expect_fault_everywhere(("render", out, "--contour", "gauss=0.5", "-o", work("nofield.png")), "gauss")


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("--strata", required=True)
    parser.add_argument("--workdir", required=True)
    parser.add_argument("--partitioners", choices=("ON", "OFF"), default="ON",
                        help="whether strata was built with METIS and PT-Scotch (STRATA_PARTITIONERS)")
    ARGS, rest = parser.parse_known_args()
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)
