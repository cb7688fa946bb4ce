"""Reading and writing the MEDIT surfaces of the command-line tests: the
points and the 0-based quads of a .mesh file (its hexahedra ignored), and a
surface (with hexahedra, if given) written back. Imported by the tests' Python snippets, with
tests/cli/lib on sys.path."""


def read(path):
    """(points, quads) of a MEDIT file: points as [x, y, z], quads 0-based."""
    toks = []
    for line in open(path):
        toks += line.split("#", 1)[0].split()
    low = [t.lower() for t in toks]
    i = low.index("vertices")
    n = int(toks[i + 1])
    points = [[float(x) for x in toks[i + 2 + 4 * k:i + 5 + 4 * k]] for k in range(n)]
    quads = []
    if "quadrilaterals" in low:
        i = low.index("quadrilaterals")
        m = int(toks[i + 1])
        quads = [[int(x) - 1 for x in toks[i + 2 + 5 * k:i + 6 + 5 * k]] for k in range(m)]
    return points, quads


def write(path, points, quads, hexes=()):
    """A surface as a MEDIT file (coordinates written exactly, %r), with
    hexahedra (0-based) if given."""
    with open(path, "w") as f:
        f.write("MeshVersionFormatted 2\nDimension 3\nVertices\n%d\n" % len(points))
        for p in points:
            f.write("%r %r %r 0\n" % tuple(p))
        f.write("Quadrilaterals\n%d\n" % len(quads))
        for q in quads:
            f.write("%d %d %d %d 0\n" % tuple(w + 1 for w in q))
        if hexes:
            f.write("Hexahedra\n%d\n" % len(hexes))
            for h in hexes:
                f.write(" ".join(str(v + 1) for v in h) + " 0\n")
        f.write("End\n")
