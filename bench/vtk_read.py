#!/usr/bin/python3
"""Times VTK's vtkXMLUnstructuredGridReader on FILE (median of RUNS after a warm-up), the
way the peer figures were measured: a fresh reader per run, Update(), data in page cache.
Prints one JSON line.   usage: vtk_read.py FILE [RUNS]"""
import json, statistics, sys, time
import vtkmodules.all as vtk


def read(path):
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    return r.GetOutput().GetNumberOfCells()


def main():
    path = sys.argv[1]
    runs = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    read(path)
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        cells = read(path)
        times.append(time.perf_counter() - t0)
    print(json.dumps({"peer": "vtkXMLUnstructuredGridReader", "cells": cells, "peer_s": statistics.median(times),
                      "peer_min_s": min(times), "peer_max_s": max(times)}))


if __name__ == "__main__":
    main()
