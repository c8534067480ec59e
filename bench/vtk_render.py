#!/usr/bin/python3
"""The VTK peer of bench/raster: VTK's offscreen rendering on Mesa llvmpipe, what a VTK or
ParaView user gets without a GPU. Debian's VTK renders offscreen only through X, so run it
under Xvfb, with llvmpipe's thread count fixed:

  LP_NUM_THREADS=2 GALLIUM_DRIVER=llvmpipe xvfb-run -a -s "-screen 0 1280x1024x24" \\
      /usr/bin/python3 bench/vtk_render.py iso.vtp --color-by distance

The surface (a .vtp of triangles, with "Normals" if it has them) is drawn opaque,
smooth-shaded (Gouraud) with VTK's default headlight, coloured through a blue-to-red
lookup table over --color-by (solid white without), into a 1280x1024 offscreen window.
The first Render() is the warm-up (shader compilation, buffer upload, colour mapping);
then --frames renders, each after the camera turns by +-0.5 degree about the view-up axis
so that every frame is really drawn and stays within half a degree of the given camera;
each frame ends with WaitForCompletion(). Prints one JSON line with the median frame time
as peer_s.

The camera follows vtkCamera: --camera-position/--focal-point/--view-up/--view-angle.
Without them it is the peer figures' camera: ResetCamera() on the bounds, then
Elevation(-60), Azimuth(30). --camera-only prints that camera and exits (no X needed);
--dump-raw writes the mesh with VTK's vertex colours for bench/osmesa_raster.c."""
import argparse, json, os, re, statistics, sys, time

import numpy as np
import vtkmodules.all as vtk
from vtkmodules.util import numpy_support as ns

BACKGROUND = (0.32, 0.34, 0.43)


def triple(text):
    try:
        v = [float(x) for x in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected x,y,z, got {text!r}")
    if len(v) != 3:
        raise argparse.ArgumentTypeError(f"expected x,y,z, got {text!r}")
    return v


def size(text):
    m = re.fullmatch(r"(\d+)x(\d+)", text)
    if not m:
        raise argparse.ArgumentTypeError(f"expected WxH, got {text!r}")
    return int(m.group(1)), int(m.group(2))


def load(path):
    """Reads a .vtp and returns triangles with normals (computed by VTK if absent)."""
    if not os.path.isfile(path):
        raise SystemExit(f"vtk_render.py: {path}: no such file")
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    pd = r.GetOutput()
    if pd.GetNumberOfPolys() == 0:
        raise SystemExit(f"vtk_render.py: {path}: no polygons")
    polys = pd.GetPolys()
    if polys.GetNumberOfConnectivityIds() != 3 * polys.GetNumberOfCells() or pd.GetNumberOfStrips():
        t = vtk.vtkTriangleFilter()
        t.SetInputData(pd)
        t.Update()
        pd = t.GetOutput()
    normals = pd.GetPointData().GetArray("Normals")
    if pd.GetPointData().GetNormals() is None and normals is not None and normals.GetNumberOfComponents() == 3:
        pd.GetPointData().SetNormals(normals)
    if pd.GetPointData().GetNormals() is None:
        n = vtk.vtkPolyDataNormals()
        n.SetInputData(pd)
        n.SplittingOff()
        n.ConsistencyOff()
        n.Update()
        pd = n.GetOutput()
    return pd


def default_camera(bounds):
    """The camera of the peer figures in the issues: ResetCamera(), Elevation(-60), Azimuth(30)."""
    ren = vtk.vtkRenderer()
    ren.ResetCamera(bounds)
    cam = ren.GetActiveCamera()
    cam.Elevation(-60)
    cam.OrthogonalizeViewUp()
    cam.Azimuth(30)
    return list(cam.GetPosition()), list(cam.GetFocalPoint()), list(cam.GetViewUp()), cam.GetViewAngle()


def mapper_for(pd, args):
    m = vtk.vtkPolyDataMapper()
    m.SetInputData(pd)
    if args.color_by:
        arr = pd.GetPointData().GetArray(args.color_by)
        if arr is None:
            raise SystemExit(f"vtk_render.py: no point field {args.color_by!r}")
        lo, hi = args.range if args.range else arr.GetRange(0)
        lut = vtk.vtkLookupTable()
        lut.SetNumberOfTableValues(256)
        lut.SetHueRange(0.667, 0.0)  # blue to red
        lut.SetRange(lo, hi)
        lut.Build()
        m.SetLookupTable(lut)
        m.SetScalarModeToUsePointFieldData()
        m.SelectColorArray(args.color_by)
        m.SetScalarRange(lo, hi)
        m.SetColorModeToMapScalars()
        m.ScalarVisibilityOn()
    else:
        m.ScalarVisibilityOff()
    return m


def dump_raw(pd, mapper, path):
    """uint32 nverts, ntris; float32 pos[3n], normal[3n]; uint8 rgba[4n]; uint32 idx[3t]."""
    pos = ns.vtk_to_numpy(pd.GetPoints().GetData()).astype(np.float32)
    nrm = ns.vtk_to_numpy(pd.GetPointData().GetNormals()).astype(np.float32)
    idx = ns.vtk_to_numpy(pd.GetPolys().GetConnectivityArray()).astype(np.uint32)
    if mapper.GetScalarVisibility():
        rgba = ns.vtk_to_numpy(mapper.MapScalars(1.0)).astype(np.uint8).reshape(-1, 4)
    else:
        rgba = np.full((pos.shape[0], 4), 255, dtype=np.uint8)
    with open(path, "wb") as fh:
        np.array([pos.shape[0], idx.size // 3], dtype="<u4").tofile(fh)
        pos.astype("<f4").tofile(fh)
        nrm.astype("<f4").tofile(fh)
        rgba.tofile(fh)
        idx.astype("<u4").tofile(fh)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("mesh", help="surface mesh (.vtp)")
    p.add_argument("--color-by", help="point field to colour by (solid white without)")
    p.add_argument("--range", type=lambda s: [float(x) for x in s.split(",")], help="lo,hi of the colour map")
    p.add_argument("--size", type=size, default=(1280, 1024), help="WxH (default 1280x1024)")
    p.add_argument("--frames", type=int, default=7, help="timed frames after the warm-up (default 7)")
    p.add_argument("--camera-position", type=triple)
    p.add_argument("--focal-point", type=triple)
    p.add_argument("--view-up", type=triple)
    p.add_argument("--view-angle", type=float)
    p.add_argument("--png", help="write the last frame here")
    p.add_argument("--dump-raw", help="write the mesh and its vertex colours for osmesa_raster, and exit")
    p.add_argument("--camera-only", action="store_true", help="print the camera as JSON and exit")
    args = p.parse_args()
    explicit = [args.camera_position, args.focal_point, args.view_up]
    if any(x is not None for x in explicit) and not all(x is not None for x in explicit):
        p.error("--camera-position, --focal-point and --view-up go together")
    if args.frames < 1:
        p.error("--frames must be at least 1")

    pd = load(args.mesh)
    triangles = pd.GetNumberOfPolys()
    if all(x is not None for x in explicit):
        position, focal, up, angle = args.camera_position, args.focal_point, args.view_up, 30.0
    else:
        position, focal, up, angle = default_camera(pd.GetBounds())
    if args.view_angle is not None:
        angle = args.view_angle
    camera = {"position": position, "focal_point": focal, "view_up": up, "view_angle": angle}
    if args.camera_only:
        print(json.dumps({"camera": camera, "triangles": triangles, "bounds": list(pd.GetBounds())}))
        return
    mapper = mapper_for(pd, args)
    if args.dump_raw:
        dump_raw(pd, mapper, args.dump_raw)
        print(json.dumps({"raw": args.dump_raw, "triangles": triangles, "camera": camera}))
        return
    if not os.environ.get("DISPLAY"):
        raise SystemExit("vtk_render.py: no X display; run it under xvfb-run -a (Debian package xvfb)")

    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetInterpolationToGouraud()
    ren = vtk.vtkRenderer()
    ren.AddActor(actor)
    ren.SetBackground(*BACKGROUND)
    win = vtk.vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetMultiSamples(0)
    win.SetSize(*args.size)
    win.AddRenderer(ren)
    cam = ren.GetActiveCamera()
    cam.SetPosition(*position)
    cam.SetFocalPoint(*focal)
    cam.SetViewUp(*up)
    cam.SetViewAngle(angle)
    ren.ResetCameraClippingRange()

    t0 = time.perf_counter()
    win.Render()
    win.WaitForCompletion()
    first = time.perf_counter() - t0
    caps = win.ReportCapabilities()
    renderer = re.search(r"OpenGL renderer string:\s*(.*)", caps)
    renderer = renderer.group(1).strip() if renderer else "?"
    if "llvmpipe" not in renderer:
        print(f"vtk_render.py: warning: OpenGL renderer is {renderer!r}, not llvmpipe", file=sys.stderr)
    times = []
    for frame in range(1, args.frames + 1):
        cam.Azimuth(0.5 if frame == 1 else (1.0 if frame % 2 else -1.0))
        ren.ResetCameraClippingRange()
        t0 = time.perf_counter()
        win.Render()
        win.WaitForCompletion()
        times.append(time.perf_counter() - t0)
    if args.png:
        w2i = vtk.vtkWindowToImageFilter()
        w2i.SetInput(win)
        w2i.ReadFrontBufferOff()
        w2i.Update()
        png = vtk.vtkPNGWriter()
        png.SetFileName(args.png)
        png.SetInputConnection(w2i.GetOutputPort())
        png.Write()
    print(json.dumps({"peer": "vtk+llvmpipe", "triangles": triangles, "first_s": round(first, 5),
                      "frames": args.frames, "peer_s": round(statistics.median(times), 5),
                      "mean_s": round(statistics.mean(times), 5), "renderer": renderer,
                      "lp_num_threads": os.environ.get("LP_NUM_THREADS", ""), "camera": camera}))


if __name__ == "__main__":
    main()
