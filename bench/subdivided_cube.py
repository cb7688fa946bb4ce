#!/usr/bin/env python3
"""Writes the surface of the unit cube with every face a k x k grid of quads
(6 k^2 quads), as MEDIT .mesh: the inputs of bench/construct.py.

  bench/subdivided_cube.py K OUT.mesh
"""
import sys


def cube_surface(k):
    index, points, quads = {}, [], []

    def vid(p):
        if p not in index:
            index[p] = len(points)
            points.append(p)
        return index[p]

    # Each face: a fixed axis at 0 or k, the other two running 0..k; the
    # corners listed so that the quad's normal points outward.
    for axis in range(3):
        for side in (0, k):
            u, v = [a for a in range(3) if a != axis]
            for i in range(k):
                for j in range(k):
                    cell = []
                    for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                        p = [0, 0, 0]
                        p[axis], p[u], p[v] = side, i + di, j + dj
                        cell.append(vid(tuple(p)))
                    # (u, v, axis) right-handed iff axis order is cyclic
                    outward = (side == k) == ((u, v) in ((1, 2), (2, 0), (0, 1)))
                    quads.append(cell if outward else cell[::-1])
    return points, quads


def write_cube(k, path):
    """The surface of cube_surface(k), scaled to the unit cube, as MEDIT .mesh."""
    points, quads = cube_surface(k)
    with open(path, "w") as f:
        f.write("MeshVersionFormatted 2\nDimension 3\n\nVertices\n%d\n" % len(points))
        for p in points:
            f.write("%.17g %.17g %.17g 0\n" % tuple(c / k for c in p))
        f.write("\nQuadrilaterals\n%d\n" % len(quads))
        for q in quads:
            f.write("%d %d %d %d 0\n" % tuple(x + 1 for x in q))
        f.write("\nEnd\n")


def main():
    if len(sys.argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    write_cube(int(sys.argv[1]), sys.argv[2])
    return 0


if __name__ == "__main__":
    sys.exit(main())
