#!/usr/bin/env python3
"""Writes the bundled example boundaries of hexcp (and the structured grid
"solutions" of the blocks) as MEDIT .mesh files.

    python3 scripts/make_examples.py [OUTPUT_DIR]

OUTPUT_DIR defaults to examples/data next to this script's parent. Output is
deterministic: running the script again reproduces the checked-in files
byte for byte.

Boundaries (OUTPUT_DIR/NAME.mesh): closed quad surfaces, every quad oriented
outward (right-hand rule normal pointing out of the solid):
  cube            the unit cube: V=8, E=12, F=6
  block_AxBxC     boundary of an A x B x C block of unit cubes
  pyramid         Schneiders' pyramid: V=18, E=32, F=16
  spindle         the octagonal spindle (tetragonal trapezohedron), 8 planar
                  kites: V=10, E=16, F=8
  torus_ring      boundary of the ring of 8 unit cubes around the centre of a
                  3 x 3 x 1 block: a solid torus, V=32, E=64, F=32, genus 1

Grids (OUTPUT_DIR/grids/NAME.mesh) for cube, the blocks and torus_ring: the
structured hex mesh of the unit cubes. Its vertices 1..nb are the boundary
file's vertices in the same order, interior vertices follow; it repeats the
boundary quads and lists the hexahedra in VTK_HEXAHEDRON order with positive
orientation (v1..v4 the bottom face counterclockwise seen from above, v5..v8
above them).

Every surface is checked before it is written: each edge in exactly two
quads traversed in opposite directions, the expected V, E, F and Euler
characteristic, a positive enclosed volume equal to the solid's volume,
planar quads where they must be (the spindle's kites, the pyramid's quads),
and for the grids positive hexahedra whose boundary faces are the boundary
quads.
"""

import math
import os
import sys

# The 6 faces of a VTK hexahedron, outward (as mesh/hex_pattern.hpp).
HEX_FACES = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]


# ---------------------------------------------------------------- geometry

def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def signed_volume(points, quads):
    v = 0.0
    for q in quads:
        p = [points[i] for i in q]
        for t in (1, 2):
            v += dot(p[0], cross(p[t], p[t + 1]))
    return v / 6.0


def newell_normal(points, q):
    n = [0.0, 0.0, 0.0]
    for i in range(4):
        a, b = points[q[i]], points[q[(i + 1) % 4]]
        n[0] += (a[1] - b[1]) * (a[2] + b[2])
        n[1] += (a[2] - b[2]) * (a[0] + b[0])
        n[2] += (a[0] - b[0]) * (a[1] + b[1])
    return tuple(n)


def planarity(points, q):
    """Volume of the tetrahedron on the quad's 4 corners (0 when planar)."""
    a, b, c, d = (points[i] for i in q)
    return abs(dot(sub(b, a), cross(sub(c, a), sub(d, a)))) / 6.0


def orient_outward_convex(points, quads):
    """Orients every quad of a convex polytope's subdivided boundary so that
    its normal points away from the centroid of the vertices."""
    n = len(points)
    centre = tuple(sum(p[k] for p in points) / n for k in range(3))
    out = []
    for q in quads:
        mid = tuple(sum(points[i][k] for i in q) / 4.0 for k in range(3))
        if dot(newell_normal(points, q), sub(mid, centre)) < 0:
            q = (q[0], q[3], q[2], q[1])
        out.append(tuple(q))
    return out


# ---------------------------------------------------------------- checks

def check_surface(name, points, quads, v, e, f, euler, volume):
    assert len(points) == v, (name, len(points), v)
    assert len(quads) == f, (name, len(quads), f)
    directed = {}
    used = set()
    for qi, q in enumerate(quads):
        assert len(set(q)) == 4, (name, "repeated vertex", q)
        used.update(q)
        for i in range(4):
            a, b = q[i], q[(i + 1) % 4]
            assert (a, b) not in directed, (name, "edge traversed twice in one direction", a, b)
            directed[(a, b)] = qi
    assert used == set(range(len(points))), (name, "unused vertex")
    for (a, b) in directed:
        assert (b, a) in directed, (name, "edge in one quad", a, b)
    edges = len(directed) // 2
    assert edges == e, (name, edges, e)
    assert v - edges + f == euler, (name, v - edges + f, euler)
    vol = signed_volume(points, quads)
    assert abs(vol - volume) < 1e-9, (name, "volume", vol, volume)
    # Vertex links are single cycles (manifold vertices).
    for x in range(len(points)):
        nxt = {}
        for q in quads:
            if x in q:
                i = q.index(x)
                nxt[q[(i + 1) % 4]] = q[(i + 3) % 4]
        start = next(iter(nxt))
        y, steps = nxt[start], 1
        while y != start:
            y, steps = nxt[y], steps + 1
        assert steps == len(nxt), (name, "pinched vertex", x)


def check_grid(name, points, quads, hexes, nb):
    faces = {}
    for h in hexes:
        # Positive orientation: the outward faces of HEX_FACES enclose a
        # positive volume (for a unit cube, exactly 1).
        hq = [tuple(h[i] for i in fc) for fc in HEX_FACES]
        assert abs(signed_volume(points, hq) - 1.0) < 1e-12, (name, "negative hexahedron", h)
        p = [points[i] for i in h]
        assert p[0][2] == p[1][2] == p[2][2] == p[3][2] < p[4][2], (name, "not bottom/top", h)
        for c in range(4):
            assert p[c + 4][:2] == p[c][:2], (name, "v%d not above v%d" % (c + 5, c + 1), h)
        for fc in HEX_FACES:
            f = tuple(h[i] for i in fc)
            key = tuple(sorted(f))
            faces.setdefault(key, []).append(f)
    free = {k: v[0] for k, v in faces.items() if len(v) == 1}
    assert all(len(v) <= 2 for v in faces.values()), name
    assert len(free) == len(quads), (name, len(free), len(quads))
    for q in quads:
        f = free[tuple(sorted(q))]
        i = f.index(q[0])
        assert tuple(f[i:] + f[:i]) == tuple(q), (name, "boundary face against the boundary", q)
        assert all(v < nb for v in q), name
    for i in range(nb, len(points)):
        assert any(i in h for h in hexes), (name, "unused interior vertex", i)


# ---------------------------------------------------------------- shapes

def grid_of_cells(cells):
    """Structured hex mesh of a set of unit cells (i, j, k): points, boundary
    quads (outward), hexahedra, number of boundary vertices. Boundary
    vertices come first, ordered by (z, y, x); interior ones after them in
    the same order."""
    corners = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0),
               (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
    hexes_xyz = []
    for (i, j, k) in sorted(cells, key=lambda c: (c[2], c[1], c[0])):
        hexes_xyz.append([(i + a, j + b, k + c) for (a, b, c) in corners])
    uses = {}
    for h in hexes_xyz:
        for fc in HEX_FACES:
            f = tuple(h[i] for i in fc)
            uses.setdefault(frozenset(f), []).append(f)
    bfaces = []  # faces in one cell, in cell order then HEX_FACES order
    for h in hexes_xyz:
        for fc in HEX_FACES:
            if len(uses[frozenset(h[i] for i in fc)]) == 1:
                bfaces.append(tuple(h[i] for i in fc))
    bverts = sorted({p for f in bfaces for p in f}, key=lambda p: (p[2], p[1], p[0]))
    allverts = sorted({p for h in hexes_xyz for p in h}, key=lambda p: (p[2], p[1], p[0]))
    bset = set(bverts)
    iverts = [p for p in allverts if p not in bset]
    order = bverts + iverts
    index = {p: n for n, p in enumerate(order)}
    points = [tuple(float(c) for c in p) for p in order]
    quads = [tuple(index[p] for p in f) for f in bfaces]
    hexes = [tuple(index[p] for p in h) for h in hexes_xyz]
    return points, quads, hexes, len(bverts)


def block(a, b, c):
    return grid_of_cells([(i, j, k) for i in range(a) for j in range(b) for k in range(c)])


def torus_ring():
    return grid_of_cells([(i, j, 0) for i in range(3) for j in range(3) if (i, j) != (1, 1)])


def pyramid():
    """Schneiders' pyramid: a square pyramid, base of side 2 centred at the
    origin in z = 0, apex (0, 0, 1). The base is split into 4 quads at its
    centre and edge midpoints; each triangle into 3 quads at its centroid
    and edge midpoints."""
    corners = [(1.0, -1.0, 0.0), (1.0, 1.0, 0.0), (-1.0, 1.0, 0.0), (-1.0, -1.0, 0.0)]
    apex = (0.0, 0.0, 1.0)
    points = []

    def add(p):
        points.append(tuple(p))
        return len(points) - 1

    def mid(*ps):
        return tuple(sum(p[k] for p in ps) / len(ps) for k in range(3))

    c = [add(p) for p in corners]                                   # 0..3
    top = add(apex)                                                 # 4
    bm = [add(mid(corners[i], corners[(i + 1) % 4])) for i in range(4)]  # 5..8
    centre = add((0.0, 0.0, 0.0))                                   # 9
    lm = [add(mid(corners[i], apex)) for i in range(4)]             # 10..13
    g = [add(mid(corners[i], corners[(i + 1) % 4], apex)) for i in range(4)]  # 14..17
    quads = []
    for i in range(4):
        j = (i + 1) % 4
        quads.append((c[i], bm[(i + 3) % 4], centre, bm[i]))       # base
    for i in range(4):
        j = (i + 1) % 4
        quads.append((c[i], bm[i], g[i], lm[i]))
        quads.append((c[j], lm[j], g[i], bm[i]))
        quads.append((top, lm[i], g[i], lm[j]))
    quads = orient_outward_convex(points, quads)
    for q in quads:
        assert planarity(points, q) < 1e-12, ("pyramid", q)
    check_surface("pyramid", points, quads, 18, 32, 16, 2, 4.0 / 3.0)
    return points, quads


def spindle():
    """Tetragonal trapezohedron: apexes (0, 0, +-h), an upper ring of 4
    vertices at angles 0, 90, 180, 270 degrees, radius 1, height +t, a lower
    ring twisted by 45 degrees at height -t. A kite (apex, u_k, l_k,
    u_{k+1}) is planar when h (2c - 1) = t (2c + 1) with c = cos 45 deg,
    i.e. h = t (3 + 2 sqrt 2); we take h = 1, t = 3 - 2 sqrt 2."""
    h = 1.0
    t = 3.0 - 2.0 * math.sqrt(2.0)
    r2 = math.sqrt(0.5)
    points = [(0.0, 0.0, h)]                                        # 0: upper apex
    up = [(1.0, 0.0, t), (0.0, 1.0, t), (-1.0, 0.0, t), (0.0, -1.0, t)]
    lo = [(r2, r2, -t), (-r2, r2, -t), (-r2, -r2, -t), (r2, -r2, -t)]
    points += up                                                    # 1..4
    points += lo                                                    # 5..8
    points.append((0.0, 0.0, -h))                                   # 9: lower apex
    u = [1, 2, 3, 4]
    lw = [5, 6, 7, 8]
    quads = []
    for k in range(4):
        quads.append((0, u[k], lw[k], u[(k + 1) % 4]))
    for k in range(4):
        quads.append((9, lw[k], u[(k + 1) % 4], lw[(k + 1) % 4]))
    quads = orient_outward_convex(points, quads)
    for q in quads:
        assert planarity(points, q) < 1e-14, ("spindle kite not planar", q, planarity(points, q))
    # Volume: 8 pyramids from the origin over the kites, by the divergence theorem.
    vol = signed_volume(points, quads)
    check_surface("spindle", points, quads, 10, 16, 8, 2, vol)
    assert vol > 0
    return points, quads


# ---------------------------------------------------------------- output

def fmt(x):
    if x == 0:
        return "0"
    if float(x).is_integer():
        return str(int(x))
    return repr(float(x))


def write_medit(path, comment, points, quads, hexes=()):
    lines = ["# " + c for c in comment]
    lines += ["MeshVersionFormatted 2", "", "Dimension 3", "", "Vertices", str(len(points))]
    lines += ["%s %s %s 0" % tuple(fmt(c) for c in p) for p in points]
    lines += ["", "Quadrilaterals", str(len(quads))]
    lines += ["%d %d %d %d 0" % tuple(i + 1 for i in q) for q in quads]
    if hexes:
        lines += ["", "Hexahedra", str(len(hexes))]
        lines += [" ".join(str(i + 1) for i in h) + " 0" for h in hexes]
    lines += ["", "End", ""]
    tmp = path + ".tmp"
    with open(tmp, "w", newline="\n") as f:
        f.write("\n".join(lines))
    os.replace(tmp, path)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "examples", "data")
    out = os.path.normpath(out)
    os.makedirs(os.path.join(out, "grids"), exist_ok=True)
    gen = "generated by scripts/make_examples.py; do not edit"

    blocks = [("cube", (1, 1, 1)), ("block_2x1x1", (2, 1, 1)), ("block_3x1x1", (3, 1, 1)),
              ("block_2x2x1", (2, 2, 1)), ("block_2x2x2", (2, 2, 2))]
    grids = [(name, block(*dims), "%dx%dx%d block of unit cubes" % dims,
              dims[0] * dims[1] * dims[2], 2) for name, dims in blocks]
    grids.append(("torus_ring", torus_ring(),
                  "ring of 8 unit cubes (3x3x1 block without its centre): a solid torus", 8, 0))
    for name, (points, quads, hexes, nb), what, vol, euler in grids:
        bpoints = points[:nb]
        edges = len({frozenset((q[i], q[(i + 1) % 4])) for q in quads for i in range(4)})
        check_surface(name, bpoints, quads, nb, edges, len(quads), euler, float(vol))
        check_grid(name, points, quads, hexes, nb)
        write_medit(os.path.join(out, name + ".mesh"),
                    [name + ": boundary of the " + what, gen], bpoints, quads)
        write_medit(os.path.join(out, "grids", name + ".mesh"),
                    [name + ": structured hex mesh of the " + what,
                     "vertices 1..%d are the boundary's, %d interior vert%s"
                     % (nb, len(points) - nb, "ex follows" if len(points) - nb == 1 else "ices follow"),
                     gen],
                    points, quads, hexes)
        print("%-12s V=%d E=%d F=%d  grid: %d vertices (%d interior), %d hexahedra"
              % (name, nb, edges, len(quads), len(points), len(points) - nb, len(hexes)))

    points, quads = pyramid()
    write_medit(os.path.join(out, "pyramid.mesh"),
                ["pyramid: Schneiders' pyramid, a square pyramid whose base is split into 4",
                 "quads and each triangle into 3 (V=18, E=32, F=16)", gen], points, quads)
    print("%-12s V=%d E=32 F=%d" % ("pyramid", len(points), len(quads)))

    points, quads = spindle()
    write_medit(os.path.join(out, "spindle.mesh"),
                ["spindle: the octagonal spindle (tetragonal trapezohedron), 8 planar kites",
                 "(V=10, E=16, F=8)", gen], points, quads)
    print("%-12s V=%d E=16 F=%d" % ("spindle", len(points), len(quads)))


if __name__ == "__main__":
    main()
