#!/usr/bin/python3
"""strata's Gmsh reader against Gmsh itself and VTK.

Meshes two geometries with the gmsh program (a box with a spherical hole: tetrahedra and
boundary triangles; a hybrid block: hexahedra, prisms, tetrahedra and the pyramids between
them), writes each as MSH 4.1 and MSH 2.2 (Gmsh's re-exports of the one mesh), ASCII and
binary, and checks that
  - `strata info --json` reports the node and element counts, per element type, that an
    independent parse of the ASCII .msh finds, and the range of physical tags it implies;
  - after `strata convert x.msh x.vtu`, VTK's vtkCellSizeFilter finds every 3D cell's signed
    volume positive (strata reorders Gmsh's prisms to VTK's wedges) and the volumes adding up
    to the domain's (the hybrid block's exactly, the holed box's as its tetrahedra enclose).
Usage: gmsh_interop.py --strata PATH [--keep DIR]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

GMSH_TYPES = {15: "vertex", 1: "line", 2: "triangle", 3: "quad", 4: "tetra", 5: "hexahedron", 6: "wedge",
              7: "pyramid"}
VTK_TYPES = {1: "vertex", 3: "line", 5: "triangle", 9: "quad", 10: "tetra", 12: "hexahedron", 13: "wedge",
             14: "pyramid"}

HOLE_GEO = """
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Sphere(2) = {0.5, 0.5, 0.5, 0.25};
BooleanDifference(3) = { Volume{1}; Delete; }{ Volume{2}; Delete; };
Physical Volume("solid", 7) = {3};
Physical Surface("walls", 8) = {1, 2, 3};
Physical Surface("hole", 9) = {7};
Mesh.CharacteristicLengthMax = 0.2;
"""

# Hexahedra from a recombined, extruded square; tetrahedra above them (with pyramids on the
# hexahedra's quad faces); prisms from an extruded triangulated square beside them.
HYBRID_GEO = """
lc = 0.4;
Point(1) = {0, 0, 0, lc}; Point(2) = {1, 0, 0, lc}; Point(3) = {1, 1, 0, lc}; Point(4) = {0, 1, 0, lc};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Transfinite Curve{1, 2, 3, 4} = 4; Transfinite Surface{1}; Recombine Surface{1};
hex[] = Extrude {0, 0, 1} { Surface{1}; Layers{3}; Recombine; };
tet[] = Extrude {0, 0, 1} { Surface{hex[0]}; };
Point(110) = {2, 0, 0, lc}; Point(111) = {2, 1, 0, lc};
Line(110) = {2, 110}; Line(111) = {110, 111}; Line(112) = {111, 3};
Curve Loop(2) = {110, 111, 112, -2}; Plane Surface(200) = {2};
pri[] = Extrude {0, 0, 1} { Surface{200}; Layers{3}; Recombine; };
Physical Volume("hexes", 1) = {hex[1]};
Physical Volume("tets", 2) = {tet[1]};
Physical Volume("prisms", 3) = {pri[1]};
Physical Surface("bottom", 4) = {1, 200};
"""
HYBRID_VOLUME = 3.0


def run(*command):
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(f"FAIL: {' '.join(command)} exited {result.returncode}\n{result.stdout}\n{result.stderr}")
    return result.stdout


def parse_msh_ascii(path):
    """Node count, element counts per type and the physical tag of each element's entity."""
    with open(path) as f:
        lines = f.read().split("\n")
    sections, i = {}, 0
    while i < len(lines):
        if lines[i].startswith("$") and not lines[i].startswith("$End"):
            name = lines[i][1:].strip()
            end = lines.index("$End" + name, i)
            sections[name] = " ".join(lines[i + 1:end]).split()
            i = end
        i += 1
    assert sections["MeshFormat"][:2] == ["4.1", "0"], sections["MeshFormat"]

    physical = {}
    t = [float(x) for x in sections["Entities"]]
    counts, k = [int(x) for x in t[:4]], 4
    for dim in range(4):
        for _ in range(counts[dim]):
            tag = int(t[k]); k += 1 + (3 if dim == 0 else 6)
            n = int(t[k]); k += 1
            if n:
                physical[(dim, tag)] = int(t[k])
            k += n
            if dim > 0:
                k += 1 + int(t[k])

    t = sections["Nodes"]
    nodes, coordinates, k = int(t[1]), {}, 4
    for _ in range(int(t[0])):
        dim, _, parametric, n = (int(x) for x in t[k:k + 4]); k += 4
        tags = [int(x) for x in t[k:k + n]]; k += n
        width = 3 + (dim if parametric else 0)
        for j, tag in enumerate(tags):
            coordinates[tag] = [float(x) for x in t[k + j * width:k + j * width + 3]]
        k += n * width

    t = [int(x) for x in sections["Elements"]]
    blocks, k = t[0], 4
    per_type, physical_tags, total, tet_volume = {}, [], t[1], 0.0
    node_count = {15: 1, 1: 2, 2: 3, 3: 4, 4: 4, 5: 8, 6: 6, 7: 5}
    for _ in range(blocks):
        dim, tag, kind, n = t[k:k + 4]; k += 4
        per_type[GMSH_TYPES[kind]] = per_type.get(GMSH_TYPES[kind], 0) + n
        physical_tags += [physical.get((dim, tag), 0)] * n
        for j in range(n):
            if kind == 4:
                a, b, c, d = (coordinates[v] for v in t[k + j * 5 + 1:k + j * 5 + 5])
                tet_volume += abs(determinant([[q[i] - a[i] for i in range(3)] for q in (b, c, d)])) / 6
        k += n * (1 + node_count[kind])
    assert sum(per_type.values()) == total
    return nodes, total, per_type, physical_tags, tet_volume


def determinant(m):
    return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
            m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))


def check_info(strata, msh, expected):
    nodes, total, per_type, physical, _ = expected
    info = json.loads(run(strata, "info", msh, "--json"))
    problems = []
    if info["points"] != nodes:
        problems.append(f"points {info['points']} != gmsh's {nodes}")
    if info["cells"] != total:
        problems.append(f"cells {info['cells']} != gmsh's {total}")
    if info["shapes"] != per_type:
        problems.append(f"shapes {info['shapes']} != gmsh's {per_type}")
    fields = {f["name"]: f for f in info["fields"]}
    if fields.get("gmsh:physical", {}).get("range") != [min(physical), max(physical)]:
        problems.append(f"gmsh:physical {fields.get('gmsh:physical')} != range {[min(physical), max(physical)]}")
    if "gmsh:geometrical" not in fields:
        problems.append("no gmsh:geometrical field")
    return problems


def check_volumes(strata, msh, vtu, expected_volume, per_type):
    import vtk  # noqa: E402 (python3-vtk9; imported late so that a usage error needs no VTK)
    run(strata, "convert", msh, vtu)
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(vtu)
    reader.Update()
    grid = reader.GetOutput()
    sizes = vtk.vtkCellSizeFilter()
    sizes.SetInputData(grid)
    sizes.ComputeVolumeOn()
    sizes.Update()
    volumes = sizes.GetOutput().GetCellData().GetArray("Volume")
    problems, total, by_type = [], 0.0, {}
    for cell in range(grid.GetNumberOfCells()):
        kind = VTK_TYPES.get(grid.GetCellType(cell), str(grid.GetCellType(cell)))
        by_type[kind] = by_type.get(kind, 0) + 1
        if grid.GetCell(cell).GetCellDimension() != 3:
            continue
        v = volumes.GetValue(cell)
        total += v
        if not v > 0:
            problems.append(f"cell {cell} ({kind}) has volume {v}")
    if by_type != per_type:
        problems.append(f"VTK sees {by_type}, gmsh wrote {per_type}")
    if abs(total - expected_volume) > 1e-9 * expected_volume:
        problems.append(f"total volume {total} != {expected_volume}")
    return problems[:10], total


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--strata", required=True)
    parser.add_argument("--keep", help="write the files here and keep them")
    args = parser.parse_args()
    work = args.keep or tempfile.mkdtemp(prefix="strata_gmsh_interop_")
    os.makedirs(work, exist_ok=True)
    passed = failures = 0
    # The hole's volume is what its tetrahedra enclose (summed from the .msh, unsigned); the
    # hybrid block's is exact.
    for name, geo, volume, must_have in [("hole", HOLE_GEO, None, {"tetra", "triangle"}),
                                         ("hybrid", HYBRID_GEO, HYBRID_VOLUME,
                                          {"tetra", "hexahedron", "wedge", "pyramid", "quad", "triangle"})]:
        geo_path = os.path.join(work, name + ".geo")
        with open(geo_path, "w") as f:
            f.write(geo)
        ascii_msh = os.path.join(work, name + ".msh")
        run("gmsh", "-3", "-format", "msh41", geo_path, "-o", ascii_msh)
        # The other files are Gmsh's re-exports of the same mesh (-0: no meshing).
        others = []
        for fmt, binary in (("msh41", True), ("msh22", False), ("msh22", True)):
            path = os.path.join(work, f"{name}_{fmt}{'_bin' if binary else ''}.msh")
            run("gmsh", "-0", "-format", fmt, *(["-bin"] if binary else []), ascii_msh, "-o", path)
            others.append(path)
        expected = parse_msh_ascii(ascii_msh)
        volume = volume or expected[4]
        missing = must_have - set(expected[2])
        if missing:
            print(f"FAIL {name}: gmsh made no {sorted(missing)}; the test geometry needs fixing")
            failures += 1
        for msh in [ascii_msh] + others:
            problems = check_info(args.strata, msh, expected)
            vtu_problems, total = check_volumes(args.strata, msh, msh[:-4] + ".vtu", volume, expected[2])
            problems += vtu_problems
            label = os.path.basename(msh)
            if problems:
                failures += 1
                print(f"FAIL {label}:\n  " + "\n  ".join(problems))
            else:
                passed += 1
                print(f"ok   {label}: {expected[1]} elements {expected[2]}, volume {total:.6f}, all positive")
    if not args.keep:
        import shutil
        shutil.rmtree(work)
    print(f"{passed} passed, {failures} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
