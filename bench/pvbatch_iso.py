"""ParaView pvbatch (IceT sort-last compositing): isosurfaces of a .pvtu (one piece per rank)
rendered at 1280x1024, the way the peers were measured: the first render (geometry upload),
then 10 renders turning the camera by 1 degree; prints one RESULT line.

usage: pvbatch --force-offscreen-rendering pvbatch_iso.py IN.pvtu ISOVALUES(1|3) OUT.png"""
import statistics
import sys
import time

from paraview import servermanager as sm
from paraview.simple import (ColorBy, Contour, CreateRenderView, GetActiveCamera, Render, SaveScreenshot, Show,
                             XMLPartitionedUnstructuredGridReader, XMLUnstructuredGridReader)

path, count, png = sys.argv[1], int(sys.argv[2]), sys.argv[3]
values = [0.43] if count == 1 else [0.20, 0.43, 0.66]
ranks = sm.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
reader = XMLPartitionedUnstructuredGridReader(FileName=[path]) if path.endswith(".pvtu") else \
    XMLUnstructuredGridReader(FileName=[path])
reader.UpdatePipeline()
t0 = time.perf_counter()
contour = Contour(Input=reader)
contour.ContourBy = ["POINTS", "f"]
contour.Isosurfaces = values
contour.ComputeScalars = 1
contour.UpdatePipeline()
contour_s = time.perf_counter() - t0
triangles = contour.GetDataInformation().GetNumberOfCells()
view = CreateRenderView()
view.ViewSize = [1280, 1024]
view.OrientationAxesVisibility = 0
display = Show(contour, view)
ColorBy(display, ("POINTS", "f"))
display.RescaleTransferFunctionToDataRange(True, False)
view.ResetCamera()
camera = GetActiveCamera()
camera.Elevation(-60)
camera.Azimuth(30)
view.ResetCamera()
t0 = time.perf_counter()
Render(view)
first_s = time.perf_counter() - t0
times = []
for _ in range(10):
    camera.Azimuth(1)
    t0 = time.perf_counter()
    Render(view)
    times.append(time.perf_counter() - t0)
SaveScreenshot(png, view, ImageResolution=[1280, 1024])
print(f"RESULT ranks={ranks} isovalues={len(values)} triangles={triangles} contour_s={contour_s:.4f} "
      f"first_render_s={first_s:.4f} render_median_s={statistics.median(times):.5f}", flush=True)
