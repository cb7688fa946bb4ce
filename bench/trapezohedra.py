#!/usr/bin/env python3
"""`hexcp mesh` on the n-gonal trapezohedra (2n kites; n = 3 is the cube, n = 4 the octagonal
spindle), the boundaries the thesis found hardest in its census of even quadrangulations (5.4:
the 16-face octagonal trapezohedron needed 67 hexahedra, the 20-face decagonal one 72).

  bench/trapezohedra.py HEXCP --table FILE [--time-limit S] [--from 3] [--to 10] [--dir DIR]
                        [--weights SC,Q,F] [--csv F] [--json F] [--smoke]

Each boundary is written to DIR (planar kites: apexes (0, 0, +-1), an upper ring of n vertices at
height t, the lower ring turned by pi/n at -t, t = (1 - c) / (1 + c), c = cos(pi/n)); then
`hexcp mesh --json` with the time limit, and `hexcp check --topology` on the mesh written. One
row per n: quads, hexahedra (flips + buffer + table), interior vertices, when found, whether the
check calls it a valid ball, and the thesis's figure where it gives one. --smoke: n = 3..4 only, the
first mesh (with the table up to 6 hexahedra, built in DIR, unless --table is given); the last line says
whether every mesh was found and checked a ball.
"""
import argparse, json, math, os, subprocess, sys, tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
from results_io import write_rows  # noqa: E402
from make_examples import orient_outward_convex, write_medit  # noqa: E402  (the bundled examples' writer)

# The thesis's figures for the trapezohedra it names (5.4, and 6.1 for the spindle's smallest known).
THESIS = {4: "44 (census, 5.4); 40 smallest known (6.1)", 8: "67 (census, 5.4)", 10: "72 (census, 5.4)"}


def trapezohedron(n):
    """Points and outward quads of the n-gonal trapezohedron (planar kites)."""
    c = math.cos(math.pi / n)
    t = (1 - c) / (1 + c)
    pts = [(0.0, 0.0, 1.0)]
    pts += [(math.cos(2 * math.pi * k / n), math.sin(2 * math.pi * k / n), t) for k in range(n)]
    pts += [(math.cos(2 * math.pi * k / n + math.pi / n), math.sin(2 * math.pi * k / n + math.pi / n), -t)
            for k in range(n)]
    pts.append((0.0, 0.0, -1.0))
    up = lambda k: 1 + k % n
    lo = lambda k: 1 + n + k % n
    quads = [(0, up(k), lo(k), up(k + 1)) for k in range(n)]
    quads += [(2 * n + 1, lo(k), up(k + 1), lo(k + 1)) for k in range(n)]
    return pts, orient_outward_convex(pts, quads)


def write_trapezohedron(d, n, script):
    """DIR/trapezohedron_N.mesh, its header naming the script that wrote it; its path."""
    path = os.path.join(d, f"trapezohedron_{n}.mesh")
    pts, quads = trapezohedron(n)
    write_medit(path, [f"the {n}-gonal trapezohedron ({2 * n} kites), written by {script}"], pts, quads)
    return path


def run(a, n, d):
    path = write_trapezohedron(d, n, "bench/trapezohedra.py")
    out_dir = os.path.join(d, f"mesh_{n}")
    cmd = [a.hexcp, "mesh", path, "--table", a.table, "--time-limit", str(a.time_limit), "-o", out_dir,
           "--overwrite", "--json", "--quiet", "--no-construct"] + (["--weights", a.weights] if a.weights else [])
    p = subprocess.run(cmd, capture_output=True, text=True)
    lines = p.stdout.strip().splitlines()
    if p.returncode not in (0, 1) or not lines:  # 1: no mesh found, still with its JSON
        sys.exit(f"{' '.join(cmd)}: exit {p.returncode}: {p.stderr[-400:]}")
    m = json.loads(lines[-1])
    ball = None
    if m["found"]:
        c = subprocess.run([a.hexcp, "check", path, os.path.join(out_dir, "mesh.mesh"), "--topology"],
                           capture_output=True, text=True)
        ball = c.returncode == 0 and "a 3-ball: yes" in c.stdout
    return {"n": n, "quads": 2 * n, "found": m["found"], "hexes": m.get("hexes"),
            "interior_vertices": m.get("interior_vertices"), "search_hexes": m.get("search_hexes"),
            "buffer_hexes": m.get("buffer_hexes"), "table_hexes": m.get("table_hexes"),
            "found_after_s": m.get("found_after_s"), "expanded": m["expanded"], "hits": m["hits"],
            "fallback_started_after": m.get("fallback_started_after"),
            "time_s": m["time_s"], "valid_ball": ball, "weights": a.weights or "default",
            "thesis_hexes": THESIS.get(n, ""),
            "table": os.path.basename(a.table)}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("hexcp")
    ap.add_argument("--table", default="")
    ap.add_argument("--time-limit", type=float, default=60)
    ap.add_argument("--from", dest="first", type=int, default=3)
    ap.add_argument("--to", type=int, default=10)
    ap.add_argument("--dir", default="")
    ap.add_argument("--csv", default="")
    ap.add_argument("--json", default="")
    ap.add_argument("--weights", default="", help="SC,Q,F for hexcp mesh --weights (default: hexcp's)")
    ap.add_argument("--smoke", action="store_true")
    a = ap.parse_args()
    if a.smoke:
        a.first, a.to, a.time_limit = 3, 4, 0
    if a.first < 3 or a.to < a.first:
        sys.exit("need 3 <= --from <= --to")
    if not a.table and not a.smoke:
        sys.exit("need --table (hexcp table build --max-hexes 10 -o FILE)")
    with tempfile.TemporaryDirectory() as tmp:
        d = a.dir or tmp
        os.makedirs(d, exist_ok=True)
        if not a.table:
            a.table = os.path.join(d, "table6.bin")
            subprocess.run([a.hexcp, "table", "build", "--max-hexes", "6", "-o", a.table, "--json"],
                           check=True, capture_output=True)
        rows = []
        for n in range(a.first, a.to + 1):
            rows.append(run(a, n, d))
            r = rows[-1]
            print(f"n={n} ({2 * n} quads): {r['hexes']} hexahedra, {r['interior_vertices']} interior vertices,"
                  f" found after {r['found_after_s']} s, ball {r['valid_ball']}", file=sys.stderr)
    write_rows(rows, a.csv, a.json)
    if not a.csv:
        for r in rows:
            print(",".join(str(r[k]) for k in r))
    ok = all(r["found"] and r["valid_ball"] for r in rows)
    print(f"trapezohedra: {len(rows)} boundaries, " + ("every mesh a valid ball" if ok else "NOT every mesh found and a ball"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
