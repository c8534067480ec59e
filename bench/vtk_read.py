#!/usr/bin/python3
"""Times VTK's reader for FILE's format (median of RUNS after a warm-up), the way the peer
figures were measured: a fresh reader per run, Update(), data in page cache. Exodus files
are read with every variable on (vtkExodusIIReader reads none by default, strata all).
Prints one JSON line.   usage: vtk_read.py FILE [RUNS]"""
import json, os, statistics, sys, time
import vtkmodules.all as vtk

READERS = {".vtu": vtk.vtkXMLUnstructuredGridReader, ".vts": vtk.vtkXMLStructuredGridReader,
           ".vti": vtk.vtkXMLImageDataReader, ".vtr": vtk.vtkXMLRectilinearGridReader,
           ".vtm": vtk.vtkXMLMultiBlockDataReader, ".vtk": vtk.vtkUnstructuredGridReader,
           ".e": vtk.vtkExodusIIReader, ".exo": vtk.vtkExodusIIReader}


def cells(data):
    if data.IsA("vtkCompositeDataSet"):
        it, n = data.NewIterator(), 0
        it.InitTraversal()
        while not it.IsDoneWithTraversal():
            n += it.GetCurrentDataObject().GetNumberOfCells()
            it.GoToNextItem()
        return n
    return data.GetNumberOfCells()


def read(path):
    kind = READERS[os.path.splitext(path)[1]]
    r = kind()
    r.SetFileName(path)
    if kind is vtk.vtkExodusIIReader:
        r.UpdateInformation()
        for t in (r.NODAL, r.ELEM_BLOCK, r.GLOBAL):
            r.SetAllArrayStatus(t, 1)
    r.Update()
    return cells(r.GetOutput()), kind.__name__


def main():
    path = sys.argv[1]
    runs = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    read(path)
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        n, name = read(path)
        times.append(time.perf_counter() - t0)
    print(json.dumps({"peer": name, "cells": n, "peer_s": statistics.median(times),
                      "peer_min_s": min(times), "peer_max_s": max(times)}))


if __name__ == "__main__":
    main()
