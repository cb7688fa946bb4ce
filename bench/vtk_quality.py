#!/usr/bin/env python3
"""VTK's own scaled Jacobian of hexahedral meshes: vtkMeshQuality with
HexQualityMeasure = ScaledJacobian (Verdict), Debian's python3-vtk9.

    python3 bench/vtk_quality.py MESH... [--json] [--compare HEXCP]

Reads MEDIT .mesh files (as hexcp writes them) and legacy .vtk files. For each
file prints the minimum, maximum and median scaled Jacobian, the number of
cells with a value <= 0 (inverted or flat, as VTK's sign says) and >= 1e30
(Verdict's value for a collapsed edge). With --compare HEXCP, also runs
`HEXCP quality --json --worst N` on the file and checks that every cell's value
agrees with VTK's to 1e-9 (exit 1 if not). Exit 1 if some cell is not positive.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

try:
    import vtk  # noqa: F401  (python3-vtk9)
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import VTK_HEXAHEDRON, vtkUnstructuredGrid
    from vtkmodules.vtkFiltersVerdict import vtkMeshQuality
    from vtkmodules.vtkIOLegacy import vtkUnstructuredGridReader
except ImportError:
    # A Python other than Debian's (e.g. pyenv's) does not see python3-vtk9.
    if (os.path.exists("/usr/bin/python3") and sys.argv[0] and os.path.isfile(sys.argv[0])
            and os.path.realpath(sys.executable) != os.path.realpath("/usr/bin/python3")
            and not os.environ.get("HEXCP_VTK_REEXEC")):
        os.environ["HEXCP_VTK_REEXEC"] = "1"
        os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)
    sys.exit("vtk_quality.py: needs VTK's Python module (Debian: apt-get install python3-vtk9)")

COLLAPSED = 1e30


def read_medit(path):
    """Points and hexahedra (0-based) of a MEDIT .mesh file."""
    tokens = []
    with open(path) as f:
        for line in f:
            tokens += line.split("#", 1)[0].split()
    points, hexes, i = [], [], 0
    while i < len(tokens):
        key = tokens[i].lower()
        if key == "vertices":
            n = int(tokens[i + 1])
            vals = tokens[i + 2:i + 2 + 4 * n]
            points = [tuple(float(v) for v in vals[4 * k:4 * k + 3]) for k in range(n)]
            i += 2 + 4 * n
        elif key == "hexahedra":
            n = int(tokens[i + 1])
            vals = tokens[i + 2:i + 2 + 9 * n]
            hexes = [tuple(int(v) - 1 for v in vals[9 * k:9 * k + 8]) for k in range(n)]
            i += 2 + 9 * n
        elif key in ("quadrilaterals", "edges", "triangles", "tetrahedra"):
            n, width = int(tokens[i + 1]), {"quadrilaterals": 5, "edges": 3, "triangles": 4,
                                            "tetrahedra": 5}[key]
            i += 2 + width * n
        elif key == "dimension":
            i += 2
        else:
            i += 1
    return points, hexes


def grid_of(path):
    """A vtkUnstructuredGrid with the file's hexahedra only."""
    if path.lower().endswith(".vtk"):
        reader = vtkUnstructuredGridReader()
        reader.SetFileName(path)
        reader.Update()
        full = reader.GetOutput()
        grid = vtkUnstructuredGrid()
        grid.SetPoints(full.GetPoints())
        for c in range(full.GetNumberOfCells()):
            if full.GetCellType(c) == VTK_HEXAHEDRON:
                grid.InsertNextCell(VTK_HEXAHEDRON, full.GetCell(c).GetPointIds())
        return grid
    points, hexes = read_medit(path)
    pts = vtkPoints()
    pts.SetDataTypeToDouble()
    for p in points:
        pts.InsertNextPoint(*p)
    grid = vtkUnstructuredGrid()
    grid.SetPoints(pts)
    for h in hexes:
        grid.InsertNextCell(VTK_HEXAHEDRON, 8, h)
    return grid


def vtk_scaled_jacobians(path):
    q = vtkMeshQuality()
    q.SetInputData(grid_of(path))
    q.SetHexQualityMeasureToScaledJacobian()
    q.Update()
    arr = q.GetOutput().GetCellData().GetArray("Quality")
    return [arr.GetValue(i) for i in range(arr.GetNumberOfTuples())]


def compare_with_hexcp(hexcp, path, values):
    """Differences between hexcp quality's per-cell values and VTK's."""
    out = subprocess.run([hexcp, "quality", "--json", "--worst", str(len(values)), path],
                         capture_output=True, text=True)
    report = json.loads(out.stdout.strip().splitlines()[-1])
    problems = []
    for cell in report["worst"]:
        mine, theirs = cell["scaled_jacobian"], values[cell["hex"] - 1]
        if abs(mine - theirs) > 1e-9 * max(1.0, abs(theirs)):
            problems.append("hexahedron %d: hexcp %r, VTK %r" % (cell["hex"], mine, theirs))
    if len(report["worst"]) != len(values):
        problems.append("hexcp lists %d cells, VTK %d" % (len(report["worst"]), len(values)))
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("files", nargs="+")
    ap.add_argument("--json", action="store_true", help="one JSON object per file")
    ap.add_argument("--compare", metavar="HEXCP", help="check hexcp quality against VTK")
    args = ap.parse_args()
    status = 0
    for path in args.files:
        values = vtk_scaled_jacobians(path)
        if not values:
            print("%s: no hexahedra" % path, file=sys.stderr)
            status = 1
            continue
        finite = [0.0 if v >= COLLAPSED else v for v in values]
        rec = {"file": path, "hexes": len(values), "min": min(finite), "max": max(finite),
               "median": statistics.median(finite),
               "not_positive": sum(1 for v in values if v <= 0),
               "collapsed": sum(1 for v in values if v >= COLLAPSED)}
        rec["valid"] = rec["not_positive"] == 0 and rec["collapsed"] == 0
        if args.compare:
            rec["mismatches"] = compare_with_hexcp(args.compare, path, values)
            if rec["mismatches"]:
                status = 1
        if not rec["valid"]:
            status = 1
        if args.json:
            print(json.dumps(rec))
        else:
            print("%s: VTK scaled Jacobian min %.4f, max %.4f, median %.4f; %d of %d cells not "
                  "positive%s%s" % (path, rec["min"], rec["max"], rec["median"],
                                     rec["not_positive"], rec["hexes"],
                                     ", %d collapsed" % rec["collapsed"] if rec["collapsed"] else "",
                                     "" if not args.compare else
                                     ("; hexcp agrees" if not rec["mismatches"] else
                                      "; MISMATCH: " + "; ".join(rec["mismatches"][:3]))))
    return status


if __name__ == "__main__":
    sys.exit(main())
