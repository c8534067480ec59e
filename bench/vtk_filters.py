#!/usr/bin/python3
"""The VTK peers of bench/contour, measured as the peer figures in the issues were: SMP
backend TBB with 2 threads, each filter re-executed with Modified() + Update() on data in
memory, median of RUNS after a warm-up. Prints one JSON line per case.

usage: vtk_filters.py FILE FIELD [RUNS]"""
import json, statistics, sys, time
import vtkmodules.all as vtk

ISO1 = [0.43]
ISO3 = [0.20, 0.43, 0.66]


def timeit(flt, runs):
    flt.Update()
    ts = []
    for _ in range(runs):
        flt.Modified()
        t0 = time.perf_counter()
        flt.Update()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts), flt.GetOutput()


def emit(case, peer, seconds, out):
    print(json.dumps({"case": case, "peer": peer, "peer_s": seconds, "peer_triangles": out.GetNumberOfCells(),
                      "peer_points": out.GetNumberOfPoints()}), flush=True)


def main():
    path, field = sys.argv[1], sys.argv[2]
    runs = int(sys.argv[3]) if len(sys.argv) > 3 else 5
    smp = vtk.vtkSMPTools()
    smp.SetBackend("TBB")
    smp.Initialize(2)
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    ug = vtk.vtkUnstructuredGrid()
    ug.ShallowCopy(r.GetOutput())
    ug.GetPointData().SetActiveScalars(field)
    for case, values in (("contour 1 value", ISO1), ("contour 3 values", ISO3)):
        c3 = vtk.vtkContour3DLinearGrid()
        c3.SetInputData(ug)
        c3.MergePointsOn()
        cg = vtk.vtkContourGrid()
        cg.SetInputData(ug)
        for f in (c3, cg):
            f.SetInputArrayToProcess(0, 0, 0, vtk.vtkDataObject.FIELD_ASSOCIATION_POINTS, field)
            f.SetNumberOfContours(len(values))
            for i, v in enumerate(values):
                f.SetValue(i, v)
        emit(case, "vtkContour3DLinearGrid(merge)", *timeit(c3, runs))
        emit(case, "vtkContourGrid", *timeit(cg, runs))
    plane = vtk.vtkPlane()
    plane.SetOrigin(0.5, 0.5, 0.5)
    plane.SetNormal(0.3, 0.4, 0.866)
    lc = vtk.vtk3DLinearGridPlaneCutter()
    lc.SetInputData(ug)
    lc.SetPlane(plane)
    lc.MergePointsOn()
    emit("slice", "vtk3DLinearGridPlaneCutter(merge)", *timeit(lc, runs))
    s = vtk.vtkDataSetSurfaceFilter()
    s.SetInputData(ug)
    emit("boundary", "vtkDataSetSurfaceFilter", *timeit(s, max(1, runs // 2)))


if __name__ == "__main__":
    main()
