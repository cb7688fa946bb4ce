#!/usr/bin/env python3
"""Writes a buffer-cell template (examples/data/templates/): the mesh of a
cell found by `hexcp mesh` (or any tool), with the boundary's coordinates of
the cell file of `hexcp buffer-cells` (the unit cube) and a provenance
comment. The mesh's vertices 1..nb must be the cell file's, in its order (as
`hexcp mesh` writes them).

  scripts/make_template.py CELL.mesh MESH.mesh OUT.mesh "how it was found"
"""
import sys


def sections(path):
    """The Vertices, Quadrilaterals and Hexahedra rows of a MEDIT file."""
    out, lines, i = {}, [l.split("#")[0].strip() for l in open(path)], 0
    while i < len(lines):
        key = lines[i].lower()
        if key in ("vertices", "quadrilaterals", "hexahedra"):
            n = int(lines[i + 1])
            out[key] = [lines[i + 2 + k].split() for k in range(n)]
            i += 2 + n
        else:
            i += 1
    return out


def main():
    if len(sys.argv) != 5:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    cell, mesh = sections(sys.argv[1]), sections(sys.argv[2])
    nb = len(cell["vertices"])
    if [q[:4] for q in cell["quadrilaterals"]] != [q[:4] for q in mesh["quadrilaterals"]]:
        print(f"{sys.argv[2]}: its quads are not those of {sys.argv[1]}", file=sys.stderr)
        return 1
    points = cell["vertices"] + mesh["vertices"][nb:]
    with open(sys.argv[3], "w") as f:
        f.write(f"# hexcp buffer-cell template: a mesh of {sys.argv[1].split('/')[-1]} "
                f"({len(mesh['hexahedra'])} hexahedra, {len(points) - nb} interior vertices)\n")
        f.write(f"# {sys.argv[4]}\n")
        f.write("MeshVersionFormatted 2\nDimension 3\n\nVertices\n%d\n" % len(points))
        for p in points:
            f.write(" ".join(p[:3]) + " 0\n")
        for key, name, k in (("quadrilaterals", "Quadrilaterals", 4), ("hexahedra", "Hexahedra", 8)):
            f.write(f"\n{name}\n{len(mesh[key])}\n")
            for e in mesh[key]:
                f.write(" ".join(e[:k]) + " 0\n")
        f.write("\nEnd\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
