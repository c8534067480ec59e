#!/usr/bin/python3
"""The boundary of curved nonlinear cells at subdivision levels 1-3: `strata boundary
--subdivision L` (reads the file, tessellates every cell at level L, extracts the boundary)
against VTK reading the same file and running vtkDataSetSurfaceFilter at
NonlinearSubdivisionLevel L (which subdivides the boundary faces only), in the same
invocation. Makes its own files with VTK (tests/interop's curved blocks): quadratic tets
(1296 TETRA10) and Lagrange hexahedra of order 3 (216). Median of RUNS after a warm-up;
strata's time is its whole process (start, read, write nothing), VTK's in this process.
Prints one JSON line per case, with strata's peak memory (/usr/bin/time's %M).
usage: subdivision_boundary.py --strata PATH [--runs N] [--workdir DIR]"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import vtk

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "interop"))
import lagrange_interop as lagrange  # noqa: E402
import nonlinear_interop as nl  # noqa: E402


def files(work):
    nl.N = 6  # cubes per axis of the block
    tetra10 = os.path.join(work, "tetra10.vtu")
    nl.write_vtu(nl.make_grid(nl.lattice_cells(24), True), tetra10)
    hex64 = os.path.join(work, "lagrange_hex3.vtu")
    cells = lagrange.block_cells(72, (3, 3, 3), 6)
    nl.write_vtu(lagrange.make_grid(72, cells, lagrange.cylinder), hex64)
    return [("1296 TETRA10", tetra10), ("216 Lagrange hexahedra of order 3", hex64)]


def strata_once(strata, path, level):
    """(seconds, its JSON, its peak resident memory in KB)."""
    with tempfile.NamedTemporaryFile() as memory:
        # (/usr/bin/time measures the strata process alone: a child forked from this one
        # would count this process's memory as its own until it execs)
        command = ["/usr/bin/time", "-o", memory.name, "-f", "%M", strata, "boundary", "--json", "--subdivision",
                   str(level), path]
        start = time.perf_counter()
        r = subprocess.run(command, capture_output=True, text=True, check=True)
        seconds = time.perf_counter() - start
        return seconds, json.loads(r.stdout), int(open(memory.name).read().split()[-1])


def vtk_once(path, level):
    start = time.perf_counter()
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    surface = vtk.vtkDataSetSurfaceFilter()
    surface.SetInputConnection(reader.GetOutputPort())
    surface.SetNonlinearSubdivisionLevel(level)
    surface.Update()
    return time.perf_counter() - start, surface.GetOutput().GetNumberOfCells()


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--strata", required=True)
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--workdir")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        work = args.workdir or tmp
        os.makedirs(work, exist_ok=True)
        for name, path in files(work):
            for level in (1, 2, 3):
                strata_once(args.strata, path, level)  # warm-up (page cache, tables)
                vtk_once(path, level)
                ours = [strata_once(args.strata, path, level) for _ in range(args.runs)]
                theirs = [vtk_once(path, level) for _ in range(args.runs)]
                strata_s = statistics.median(t for t, _, _ in ours)
                peer_s = statistics.median(t for t, _ in theirs)
                rss = max(kb for _, _, kb in ours)
                print(json.dumps({"bench": "subdivision_boundary", "case": f"{name} / level {level}",
                                  "strata_s": round(strata_s, 4), "peer": "vtkDataSetSurfaceFilter",
                                  "peer_s": round(peer_s, 4), "ratio": round(peer_s / strata_s, 2),
                                  "strata_area": round(ours[0][1]["area"], 6), "strata_max_rss_kb": rss}),
                      flush=True)


if __name__ == "__main__":
    main()
