#!/usr/bin/python3
"""strata render against VTK on Mesa llvmpipe: the same surfaces, drawn with the same
explicit camera (vtkCamera's meaning: perspective, vertical view angle in degrees) at the
same size, give coverage masks (pixel != background) that agree in at least 99 % of pixels.

VTK on Debian renders offscreen only through X, so its half runs under `xvfb-run -a`
(Debian package xvfb, which scripts/setup installs); without it the test fails. The surfaces
are strata's own (contour, boundary and slice written as .vtp), so that the comparison is of
the renderers, not of the filters. strata draws them from the .vtp and, through its
--contour/--boundary/--slice options, from the grid.

usage: render_vtk.py --strata PATH --workdir DIR"""
import argparse, json, os, shutil, subprocess, sys, unittest

ARGS = None
SIZE = (320, 240)
BACKGROUND = (51, 204, 26)  # not grey, so that no lit white surface can match it
AGREEMENT = 0.99
MIN_COVERAGE = 0.03  # of the image; an empty or nearly empty picture fails

CAMERA_BOX = {"position": [2.3, -1.5, 1.8], "focal_point": [0.5, 0.45, 0.5], "view_up": [0.0, 0.0, 1.0],
              "view_angle": 20.0}
CAMERA_SHELL = {"position": [2.2, 1.4, 1.6], "focal_point": [0.0, 0.0, 0.0], "view_up": [0.0, 0.0, 1.0],
                "view_angle": 45.0}
CAMERA_SLICE = {"position": [1.4, 0.1, 3.1], "focal_point": [0.5, 0.5, 0.5], "view_up": [0.0, 1.0, 0.0],
                "view_angle": 35.0}


def strata(*args):
    r = subprocess.run([ARGS.strata, *args], capture_output=True, text=True, timeout=300)
    if r.returncode != 0:
        raise AssertionError(f"strata {' '.join(args)} failed ({r.returncode}): {r.stderr.strip()}")
    return r.stdout


def work(name):
    os.makedirs(ARGS.workdir, exist_ok=True)
    return os.path.join(ARGS.workdir, name)


def camera_args(cam):
    return ["--camera-position", ",".join(map(repr, cam["position"])),
            "--focal-point", ",".join(map(repr, cam["focal_point"])),
            "--view-up", ",".join(map(repr, cam["view_up"])),
            "--view-angle", repr(cam["view_angle"])]


# ---------------------------------------------------------------- VTK half (under Xvfb)

def vtk_render_all(jobs):
    """Renders each job {"mesh": .vtp, "png": out, "camera": {...}} offscreen with VTK."""
    import vtkmodules.all as vtk
    win = vtk.vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.SetMultiSamples(0)
    win.SetSize(*SIZE)
    for job in jobs:
        r = vtk.vtkXMLPolyDataReader()
        r.SetFileName(job["mesh"])
        r.Update()
        mapper = vtk.vtkPolyDataMapper()
        mapper.SetInputData(r.GetOutput())
        mapper.ScalarVisibilityOff()
        actor = vtk.vtkActor()
        actor.SetMapper(mapper)
        actor.GetProperty().SetInterpolationToGouraud()
        ren = vtk.vtkRenderer()
        ren.AddActor(actor)
        ren.SetBackground(*(c / 255.0 for c in BACKGROUND))
        cam = ren.GetActiveCamera()
        cam.SetPosition(*job["camera"]["position"])
        cam.SetFocalPoint(*job["camera"]["focal_point"])
        cam.SetViewUp(*job["camera"]["view_up"])
        cam.SetViewAngle(job["camera"]["view_angle"])
        ren.ResetCameraClippingRange()
        win.AddRenderer(ren)
        win.Render()
        w2i = vtk.vtkWindowToImageFilter()
        w2i.SetInput(win)
        w2i.ReadFrontBufferOff()
        w2i.Update()
        png = vtk.vtkPNGWriter()
        png.SetFileName(job["png"])
        png.SetInputConnection(w2i.GetOutputPort())
        png.Write()
        win.RemoveRenderer(ren)
        caps = win.ReportCapabilities()
        if "llvmpipe" not in caps:
            print("render_vtk.py: warning: VTK is not rendering with llvmpipe", file=sys.stderr)


def run_vtk(jobs):
    xvfb = shutil.which("xvfb-run")
    if xvfb is None:
        raise AssertionError("xvfb-run not found: VTK renders offscreen only through X on Debian; "
                             "install the xvfb package (scripts/setup does)")
    spec = work("vtk_jobs.json")
    with open(spec, "w") as fh:
        json.dump(jobs, fh)
    env = dict(os.environ, LP_NUM_THREADS="2", GALLIUM_DRIVER="llvmpipe")
    r = subprocess.run([xvfb, "-a", "-s", "-screen 0 640x480x24", "/usr/bin/python3", os.path.abspath(__file__),
                        "--vtk-jobs", spec], capture_output=True, text=True, timeout=300, env=env)
    if r.returncode != 0:
        raise AssertionError(f"VTK under xvfb-run failed ({r.returncode}): {r.stderr.strip()}")


# ---------------------------------------------------------------- masks

def read_png(path):
    """The image as a (height, width, channels) array, rows in the same order for any PNG."""
    import vtkmodules.all as vtk
    from vtkmodules.util import numpy_support as ns
    if not os.path.isfile(path):
        raise AssertionError(f"{path}: no image written")
    r = vtk.vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    scalars = img.GetPointData().GetScalars()
    if scalars is None or w * h == 0:
        raise AssertionError(f"{path}: not a readable PNG")
    return ns.vtk_to_numpy(scalars).reshape(h, w, -1)


def coverage(img):
    import numpy as np
    rgb = img[:, :, :3] if img.shape[2] >= 3 else np.repeat(img[:, :, :1], 3, axis=2)
    return np.any(rgb != np.array(BACKGROUND, dtype=rgb.dtype), axis=2)


def write_diff(path, ours, theirs):
    """White: both cover; red: strata only; blue: VTK only."""
    import numpy as np
    import vtkmodules.all as vtk
    from vtkmodules.util import numpy_support as ns
    rgb = np.zeros(ours.shape + (3,), dtype=np.uint8)
    rgb[ours & theirs] = (255, 255, 255)
    rgb[ours & ~theirs] = (255, 0, 0)
    rgb[~ours & theirs] = (0, 0, 255)
    img = vtk.vtkImageData()
    img.SetDimensions(ours.shape[1], ours.shape[0], 1)
    arr = ns.numpy_to_vtk(rgb.reshape(-1, 3), deep=1, array_type=vtk.VTK_UNSIGNED_CHAR)
    img.GetPointData().SetScalars(arr)
    w = vtk.vtkPNGWriter()
    w.SetFileName(path)
    w.SetInputData(img)
    w.Write()


# ---------------------------------------------------------------- the test

class RenderCoverage(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        box = work("box.vtu")
        shell = work("shell.vtu")
        strata("generate", "box", "--shape", "tet", "--n", "16", "--jitter", "0.1", "-o", box)
        strata("generate", "shell", "--mt", "8", "--nr", "4", "-o", shell)
        strata("contour", box, "--field", "gauss", "--values", "0.43", "-o", work("iso.vtp"))
        strata("boundary", shell, "-o", work("shell_boundary.vtp"))
        strata("slice", box, "--plane", "0.5,0.5,0.5,0.3,0.4,0.866", "-o", work("slice.vtp"))
        cls.scenes = {
            # name: (strata render arguments, the .vtp VTK draws, camera)
            "iso_vtp": ([work("iso.vtp")], work("iso.vtp"), CAMERA_BOX),
            "iso_contour": ([box, "--contour", "gauss=0.43"], work("iso.vtp"), CAMERA_BOX),
            "shell_boundary": ([shell, "--boundary"], work("shell_boundary.vtp"), CAMERA_SHELL),
            "slice": ([box, "--slice", "0.5,0.5,0.5,0.3,0.4,0.866"], work("slice.vtp"), CAMERA_SLICE),
        }
        run_vtk([{"mesh": vtp, "png": work(f"{name}.vtk.png"), "camera": cam}
                 for name, (_, vtp, cam) in cls.scenes.items()])

    def check(self, name):
        args, _, cam = self.scenes[name]
        ours_png = work(f"{name}.strata.png")
        if os.path.exists(ours_png):
            os.remove(ours_png)
        out = strata("render", *args, *camera_args(cam), "--size", f"{SIZE[0]}x{SIZE[1]}",
                     "--background", "#%02x%02x%02x" % BACKGROUND, "-o", ours_png, "--json")
        report = json.loads(out)
        self.assertGreater(report["triangles"], 0, f"{name}: strata drew no triangles")
        ours_img, theirs_img = read_png(ours_png), read_png(work(f"{name}.vtk.png"))
        self.assertEqual(ours_img.shape[:2], (SIZE[1], SIZE[0]), f"{name}: strata's image size")
        self.assertEqual(theirs_img.shape[:2], (SIZE[1], SIZE[0]), f"{name}: VTK's image size")
        for corner in (ours_img[0, 0, :3], theirs_img[0, 0, :3]):
            self.assertEqual(tuple(int(c) for c in corner), BACKGROUND, f"{name}: corner pixel is not the background")
        ours, theirs = coverage(ours_img), coverage(theirs_img)
        total = ours.size
        for who, mask in (("strata", ours), ("VTK", theirs)):
            self.assertGreater(mask.sum(), MIN_COVERAGE * total, f"{name}: {who}'s image is (nearly) all background")
            self.assertLess(mask.sum(), (1 - MIN_COVERAGE) * total, f"{name}: {who}'s image is (nearly) all covered")
        agree = float((ours == theirs).sum()) / total
        union = float((ours | theirs).sum())
        iou = float((ours & theirs).sum()) / union
        msg = (f"{name}: masks agree in {100 * agree:.2f} % of pixels (IoU {iou:.4f}; strata covers {ours.sum()}, "
               f"VTK {theirs.sum()} of {total})")
        print(msg, file=sys.stderr)
        if agree < AGREEMENT:
            write_diff(work(f"{name}.diff.png"), ours, theirs)
            self.fail(msg + f"; see {work(name + '.diff.png')} (red: strata only, blue: VTK only)")

    def test_isosurface_vtp(self):
        self.check("iso_vtp")

    def test_isosurface_contour_option(self):
        self.check("iso_contour")

    def test_shell_boundary(self):
        self.check("shell_boundary")

    def test_slice(self):
        self.check("slice")


if __name__ == "__main__":
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--strata", help="the strata executable")
    p.add_argument("--workdir", help="directory for the generated meshes and images")
    p.add_argument("--vtk-jobs", help=argparse.SUPPRESS)  # internal: the VTK half, run under xvfb-run
    ARGS, rest = p.parse_known_args()
    if ARGS.vtk_jobs:
        with open(ARGS.vtk_jobs) as fh:
            vtk_render_all(json.load(fh))
        sys.exit(0)
    if not ARGS.strata or not ARGS.workdir:
        p.error("--strata and --workdir are required")
    unittest.main(argv=[sys.argv[0]] + rest, verbosity=2)
