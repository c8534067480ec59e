#!/usr/bin/python3
"""strata's readers of VTK's structured, multiblock and series files against VTK itself.

Makes its own files with VTK's writers: XML ImageData, StructuredGrid and RectilinearGrid
(ascii, appended raw and base64, inline base64, zlib-compressed or not), their parallel forms split into pieces, a flat
(2D) image, a multiblock of mixed leaves in nested blocks, a .pvd written by hand, the legacy
structured points / structured grid / rectilinear grid / polydata writers (ASCII and BINARY),
and an image appended into a .vtu (voxels). For each file it checks
  - `strata info --json`: cells, points, and each array's name, association and (one
    component) range equal what VTK's reader makes of the same file;
  - `strata boundary --json` area within 0.5 % of vtkDataSetSurfaceFilter + vtkMassProperties
    for the volume datasets.
Usage: structured_interop.py --strata PATH [--keep DIR]
"""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

import vtk

FAILURES = []


def run(*command):
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"FAIL: {' '.join(command)} exited {result.returncode}\n{result.stdout}\n{result.stderr}")
    return result.stdout


def check(condition, message):
    if not condition:
        FAILURES.append(message)
        print("FAIL:", message)


# ---- Data made with VTK ------------------------------------------------------------------

def wavelet(extent=(0, 8, 0, 6, 0, 5)):
    source = vtk.vtkRTAnalyticSource()
    source.SetWholeExtent(*extent)
    return source


def with_cell_field(image):
    out = image.NewInstance()
    out.DeepCopy(image)
    ids = vtk.vtkIntArray()
    ids.SetName("cell_index")
    for i in range(out.GetNumberOfCells()):
        ids.InsertNextValue(3 * i - 7)
    out.GetCellData().AddArray(ids)
    return out


def image_data():
    source = wavelet()
    source.Update()
    image = with_cell_field(source.GetOutput())
    image.SetOrigin(-1.0, 2.0, 0.5)
    image.SetSpacing(0.5, 0.25, 0.75)
    return image


def curvilinear(image):
    to_points = vtk.vtkImageDataToPointSet()
    to_points.SetInputData(image)
    to_points.Update()
    grid = to_points.GetOutput()
    points = grid.GetPoints()
    for i in range(points.GetNumberOfPoints()):  # a smooth bend keeps every cell valid
        x, y, z = points.GetPoint(i)
        points.SetPoint(i, x + 0.1 * math.sin(y * 2.0), y + 0.05 * z * z, z + 0.1 * math.cos(x))
    return grid


def rectilinear():
    grid = vtk.vtkRectilinearGrid()
    axes = [[0.0, 0.3, 0.7, 1.5, 2.0], [-1.0, 0.0, 0.5, 2.5], [0.0, 0.25, 1.0]]
    grid.SetDimensions(*(len(a) for a in axes))
    arrays = []
    for values in axes:
        a = vtk.vtkDoubleArray()
        for v in values:
            a.InsertNextValue(v)
        arrays.append(a)
    grid.SetXCoordinates(arrays[0])
    grid.SetYCoordinates(arrays[1])
    grid.SetZCoordinates(arrays[2])
    field = vtk.vtkFloatArray()
    field.SetName("height")
    for i in range(grid.GetNumberOfPoints()):
        field.InsertNextValue(grid.GetPoint(i)[2] * 2.0 - grid.GetPoint(i)[0])
    grid.GetPointData().AddArray(field)
    return grid


def surface(polydata_source):
    polydata_source.Update()
    return polydata_source.GetOutput()


def write_xml(writer, data, path, mode=None, compressor=None):
    writer.SetFileName(path)
    writer.SetInputData(data)
    if mode == "ascii":
        writer.SetDataModeToAscii()
    elif mode == "binary":
        writer.SetDataModeToBinary()
    elif mode == "appended":
        writer.SetDataModeToAppended()
        writer.EncodeAppendedDataOff()
    elif mode == "appended64":
        writer.SetDataModeToAppended()
        writer.EncodeAppendedDataOn()
    if compressor == "zlib":
        writer.SetCompressorTypeToZLib()
    elif compressor == "lz4":
        writer.SetCompressorTypeToLZ4()
    elif compressor == "none":
        writer.SetCompressorTypeToNone()
    check(writer.Write() == 1, f"VTK could not write {path}")
    return path


def write_parallel(writer, source, path, pieces):
    writer.SetFileName(path)
    writer.SetInputConnection(source.GetOutputPort())
    writer.SetNumberOfPieces(pieces)
    writer.SetStartPiece(0)
    writer.SetEndPiece(pieces - 1)
    check(writer.Write() == 1, f"VTK could not write {path}")
    return path


def write_legacy(writer, data, path, binary):
    writer.SetFileName(path)
    writer.SetInputData(data)
    if binary:
        writer.SetFileTypeToBinary()
    else:
        writer.SetFileTypeToASCII()
    check(writer.Write() == 1, f"VTK could not write {path}")
    return path


# ---- VTK's view of a file ----------------------------------------------------------------

def vtk_read(path):
    ext = os.path.splitext(path)[1]
    if ext == ".vtk":
        reader = vtk.vtkGenericDataObjectReader()
    elif ext == ".vtm":
        reader = vtk.vtkXMLMultiBlockDataReader()
    else:
        reader = vtk.vtkXMLGenericDataObjectReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutputDataObject(0)


def leaves(data):
    if not data.IsA("vtkCompositeDataSet"):
        return [data]
    out = []
    iterator = data.NewIterator()
    iterator.InitTraversal()
    while not iterator.IsDoneWithTraversal():
        out.append(iterator.GetCurrentDataObject())
        iterator.GoToNextItem()
    return out


def strata_cells(data):
    """Cells as strata holds them: PolyData's poly-vertices, polylines, polygons of more than
    four points and strips split into vertices, segments and triangles."""
    if not data.IsA("vtkPolyData"):
        return data.GetNumberOfCells()
    count = 0
    for i in range(data.GetNumberOfCells()):
        kind, n = data.GetCellType(i), data.GetCell(i).GetNumberOfPoints()
        if kind == vtk.VTK_POLY_VERTEX:
            count += n
        elif kind == vtk.VTK_POLY_LINE:
            count += n - 1
        elif kind == vtk.VTK_TRIANGLE_STRIP:
            count += n - 2
        elif kind == vtk.VTK_POLYGON:
            count += 1 if n == 4 else n - 2
        else:
            count += 1
    return count


def vtk_arrays(data):
    """{(association, name): (components, range or None)} of a dataset."""
    out = {}
    for association, attributes in (("point", data.GetPointData()), ("cell", data.GetCellData())):
        for i in range(attributes.GetNumberOfArrays()):
            array = attributes.GetArray(i)
            if array is None:
                continue
            value_range = array.GetRange(0) if array.GetNumberOfComponents() == 1 else None
            out[(association, array.GetName())] = (array.GetNumberOfComponents(), value_range)
    return out


def vtk_area(data):
    """Area of the boundary of the 3D leaves of `data`."""
    area = 0.0
    for leaf in leaves(data):
        if leaf is None or leaf.GetNumberOfCells() == 0 or leaf.GetCell(0).GetCellDimension() != 3:
            continue
        faces = vtk.vtkDataSetSurfaceFilter()
        faces.SetInputData(leaf)
        triangles = vtk.vtkTriangleFilter()
        triangles.SetInputConnection(faces.GetOutputPort())
        mass = vtk.vtkMassProperties()
        mass.SetInputConnection(triangles.GetOutputPort())
        mass.Update()
        area += mass.GetSurfaceArea()
    return area


def close(a, b, tolerance=1e-6):
    return abs(a - b) <= tolerance * max(1.0, abs(a), abs(b))


# ---- Comparisons -------------------------------------------------------------------------

def compare_file(strata, path, expected=None, area=True, extra=()):
    """Counts, arrays and boundary area of `path` against VTK's reading of `expected` (itself)."""
    name = os.path.basename(path) + (" " + " ".join(extra) if extra else "")
    info = json.loads(run(strata, "info", "--json", path, *extra))
    data = vtk_read(expected or path)
    parts = [leaf for leaf in leaves(data) if leaf is not None]
    cells = sum(strata_cells(leaf) for leaf in parts)
    points = sum(leaf.GetNumberOfPoints() for leaf in parts)
    check(info["cells"] == cells, f"{name}: strata reads {info['cells']} cells, VTK {cells}")
    check(info["points"] == points, f"{name}: strata reads {info['points']} points, VTK {points}")
    mine = {(f["association"], f["name"]): f for f in info["fields"]}
    theirs = vtk_arrays(parts[0])
    for leaf in parts[1:]:  # a multiblock keeps the arrays every leaf has
        common = vtk_arrays(leaf)
        theirs = {k: v for k, v in theirs.items() if k in common}
    if len(parts) > 1:
        check(("cell", "block_id") in mine, f"{name}: no block_id cell field")
    for key, (components, value_range) in theirs.items():
        if key not in mine:
            check(False, f"{name}: strata has no {key[0]} array '{key[1]}' (it has {sorted(mine)})")
            continue
        check(mine[key]["components"] == components, f"{name}: {key} has {mine[key]['components']} components")
        if value_range is not None and len(parts) == 1:
            got = mine[key]["range"]
            check(close(got[0], value_range[0]) and close(got[1], value_range[1]),
                  f"{name}: {key} range {got}, VTK {value_range}")
    if area:
        boundary = json.loads(run(strata, "boundary", "--json", path, *extra))
        want = vtk_area(data)
        check(want > 0 and abs(boundary["area"] - want) <= 0.005 * want,
              f"{name}: boundary area {boundary['area']}, VTK {want}")
    print(f"ok {name}: {info['kind']}, {info['cells']} cells, {info['points']} points")
    return info


def expect_failure(strata, path, words):
    result = subprocess.run([strata, "info", path], capture_output=True, text=True)
    message = result.stderr.strip()
    check(result.returncode == 2, f"{path}: exit {result.returncode}, expected 2 ({message})")
    check(os.path.basename(path) in message and words in message and message.count("\n") == 0,
          f"{path}: message '{message}' should be one line naming the file and '{words}'")


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--strata", required=True)
    parser.add_argument("--keep")
    args = parser.parse_args()
    work = args.keep or tempfile.mkdtemp(prefix="strata_structured_")
    os.makedirs(work, exist_ok=True)
    at = lambda name: os.path.join(work, name)
    strata = args.strata

    image = image_data()
    grid = curvilinear(image)
    rgrid = rectilinear()

    # XML serial files in every encoding.
    for mode, compressor in (("ascii", None), ("binary", "zlib"), ("appended", "none"), ("appended64", "zlib"),
                             ("binary", "none")):  # (strata reads no lz4-compressed VTK XML)
        tag = f"{mode}_{compressor}"
        info = compare_file(strata, write_xml(vtk.vtkXMLImageDataWriter(), image, at(f"image_{tag}.vti"), mode,
                                              compressor))
        check(info["kind"] == "uniform", f"image_{tag}.vti: kind {info['kind']}, expected uniform")
        info = compare_file(strata, write_xml(vtk.vtkXMLStructuredGridWriter(), grid, at(f"grid_{tag}.vts"), mode,
                                              compressor))
        check(info["kind"] == "structured", f"grid_{tag}.vts: kind {info['kind']}, expected structured")
        compare_file(strata, write_xml(vtk.vtkXMLRectilinearGridWriter(), rgrid, at(f"rect_{tag}.vtr"), mode,
                                       compressor))

    # A flat image: quads (counts and arrays; its boundary is lines, not an area).
    flat_source = wavelet((0, 9, 0, 0, 0, 7))
    flat_source.Update()
    info = compare_file(strata, write_xml(vtk.vtkXMLImageDataWriter(), flat_source.GetOutput(), at("flat.vti")),
                        area=False)
    check(info["shapes"] == {"quad": info["cells"]}, f"flat.vti: cells {info['shapes']}, expected quads")

    # Parallel files: pieces split by VTK's extent translator, joined by strata.
    compare_file(strata, write_parallel(vtk.vtkXMLPImageDataWriter(), wavelet(), at("image.pvti"), 4))
    split_source = wavelet()  # kept alive: the pipeline holds it only weakly from Python
    to_points = vtk.vtkImageDataToPointSet()
    to_points.SetInputConnection(split_source.GetOutputPort())
    compare_file(strata, write_parallel(vtk.vtkXMLPStructuredGridWriter(), to_points, at("grid.pvts"), 3))
    producer = vtk.vtkTrivialProducer()  # VTK splits a rectilinear grid it is handed by extent too
    producer.SetOutput(rgrid)
    producer.SetWholeExtent(rgrid.GetExtent())
    compare_file(strata, write_parallel(vtk.vtkXMLPRectilinearGridWriter(), producer, at("rect.pvtr"), 2))

    # Multiblock: an image, a curvilinear grid in a nested block, a surface and an empty leaf.
    sphere = vtk.vtkSphereSource()
    sphere.SetCenter(20, 0, 0)
    blocks = vtk.vtkMultiBlockDataSet()
    inner = vtk.vtkMultiBlockDataSet()
    inner.SetBlock(0, grid)
    inner.SetBlock(1, None)
    moved = vtk.vtkImageData()
    moved.DeepCopy(image)
    moved.SetOrigin(-20, 0, 0)
    blocks.SetBlock(0, moved)
    blocks.SetBlock(1, inner)
    blocks.SetBlock(2, surface(sphere))
    writer = vtk.vtkXMLMultiBlockDataWriter()
    writer.SetFileName(at("blocks.vtm"))
    writer.SetInputData(blocks)
    check(writer.Write() == 1, "VTK could not write blocks.vtm")
    compare_file(strata, at("blocks.vtm"))

    # A series written by hand: the first step by default, the others by --step and --time.
    with open(at("series.pvd"), "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n<Collection>\n'
                '<DataSet timestep="0" part="0" file="image_ascii_None.vti"/>\n'
                '<DataSet timestep="0.5" part="0" file="grid_binary_zlib.vts"/>\n'
                '<DataSet timestep="1.5" part="0" file="rect_appended64_zlib.vtr"/>\n</Collection>\n</VTKFile>\n')
    info = compare_file(strata, at("series.pvd"), expected=at("image_ascii_None.vti"))
    check(info.get("times") == [0, 0.5, 1.5], f"series.pvd: times {info.get('times')}")
    compare_file(strata, at("series.pvd"), expected=at("grid_binary_zlib.vts"), extra=("--step", "1"))
    compare_file(strata, at("series.pvd"), expected=at("rect_appended64_zlib.vtr"), extra=("--time", "1.2"))

    # Legacy files, ASCII and BINARY.
    points_image = vtk.vtkImageData()
    points_image.DeepCopy(image)
    for binary in (False, True):
        tag = "binary" if binary else "ascii"
        compare_file(strata, write_legacy(vtk.vtkStructuredPointsWriter(), points_image, at(f"points_{tag}.vtk"), binary))
        compare_file(strata, write_legacy(vtk.vtkStructuredGridWriter(), grid, at(f"sgrid_{tag}.vtk"), binary))
        compare_file(strata, write_legacy(vtk.vtkRectilinearGridWriter(), rgrid, at(f"rgrid_{tag}.vtk"), binary))
        ball = vtk.vtkSphereSource()
        strips = vtk.vtkStripper()
        strips.SetInputConnection(ball.GetOutputPort())
        compare_file(strata, write_legacy(vtk.vtkPolyDataWriter(), surface(strips), at(f"strips_{tag}.vtk"), binary),
                     area=False)
        lines = vtk.vtkPolyData()
        lines.DeepCopy(surface(vtk.vtkArrowSource()))
        compare_file(strata, write_legacy(vtk.vtkPolyDataWriter(), lines, at(f"poly_{tag}.vtk"), binary), area=False)

    # An image appended into an unstructured grid: voxels.
    append = vtk.vtkAppendFilter()
    append.AddInputData(image)
    append.Update()
    compare_file(strata, write_xml(vtk.vtkXMLUnstructuredGridWriter(), append.GetOutput(), at("voxels.vtu")))

    # Bad input: one line naming the file, exit 2.
    with open(at("image_binary_zlib.vti"), "rb") as f:
        whole = f.read()
    with open(at("cut.vti"), "wb") as f:
        f.write(whole[: len(whole) * 2 // 3])
    expect_failure(strata, at("cut.vti"), "cut.vti")
    with open(at("image_ascii_None.vti")) as f:
        text = f.read()
    with open(at("wrong_extent.vti"), "w") as f:
        f.write(text.replace('WholeExtent="0 8', 'WholeExtent="0 9').replace('Extent="0 8', 'Extent="0 9'))
    expect_failure(strata, at("wrong_extent.vti"), "RTData")
    with open(at("missing.vtm"), "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="vtkMultiBlockDataSet" version="1.0">\n<vtkMultiBlockDataSet>\n'
                '<DataSet index="0" file="nowhere/leaf.vtu"/>\n</vtkMultiBlockDataSet>\n</VTKFile>\n')
    expect_failure(strata, at("missing.vtm"), "nowhere/leaf.vtu")
    with open(at("empty.pvd"), "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n<Collection>\n</Collection>\n'
                '</VTKFile>\n')
    expect_failure(strata, at("empty.pvd"), "DataSet")

    if not args.keep:
        shutil.rmtree(work)
    if FAILURES:
        sys.exit(f"{len(FAILURES)} failures")
    print("all structured interop checks passed")


if __name__ == "__main__":
    main()
