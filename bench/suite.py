#!/usr/bin/env python3
"""Run a suite of instances under a list of strategies and check that they agree.

  bench/suite.py HEXCP [--smoke] [--cap SECONDS] [--csv OUT.csv] [--json OUT.json] [--seed N]

Instances: the spindle and the pyramid at fixed levels, the bundled blocks, and boundaries of
random small polycubes (deterministic for a seed; those whose surface is not a 2-manifold are
skipped). Strategies: front heuristics, vertex and value orders, rules switched off. For every
instance, every strategy that finished must find the same number of meshes; the run says so and
exits 1 if not. Each run is capped by hexcp's own --time-limit: a run it stops exits 0 with
"complete": false and is only "not finished"; a run that exits with another status, is killed
by a signal, prints no JSON, or outlives its cap by a minute is an error, and the suite exits 1.
--smoke runs a tiny suite (for the test suite).
"""
import argparse, csv, json, os, random, signal, subprocess, sys, tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "examples", "data")

STRATEGIES = [
    ("default", []),
    ("fewest-newest", ["--front", "fewest-newest"]),
    ("first", ["--front", "first"]),
    ("in-order", ["--vertex-order", "in-order"]),
    ("decreasing", ["--value-order", "decreasing"]),
    ("gecode-precede", ["--precedence", "gecode"]),
    ("no-lookahead", ["--no-front-lookahead"]),
    ("no-front-bound", ["--no-front-bound"]),
    ("no-front-vertex-bound", ["--no-front-vertex-bound"]),
    ("2-threads", ["--threads", "2"]),
]
SMOKE_STRATEGIES = ["default", "fewest-newest", "in-order", "decreasing", "2-threads"]


def failure(cmd, p):
    """Why the finished process p of cmd is not a run to count (None if it is one)."""
    if p.returncode < 0:
        try:
            how = "killed by " + signal.Signals(-p.returncode).name
        except ValueError:
            how = "killed by signal %d" % -p.returncode
    elif p.returncode != 0:
        how = "exit status %d" % p.returncode
    elif not p.stdout.strip():
        how = "no JSON on stdout"
    else:
        return None
    return "%s: %s: %s" % (" ".join(cmd), how, p.stderr.strip()[-300:])


def run(cmd, cap):
    """Runs cmd (a run capped at `cap` s by its own --time-limit, or 0: not capped); returns (the
    last stdout line as JSON, or {}; the reason it failed, or None)."""
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=cap + 60 if cap else None)
    except subprocess.TimeoutExpired:
        return {}, "%s: still running a minute after its --time-limit %g: killed" % (" ".join(cmd), cap)
    why = failure(cmd, p)
    if why:
        return {}, why
    try:
        return json.loads(p.stdout.strip().splitlines()[-1]), None
    except ValueError:
        return {}, "%s: the last stdout line is not JSON: %s" % (" ".join(cmd), p.stdout.strip()[-300:])


def polycube_mesh(cells, path):
    """The boundary of a set of unit cubes as a MEDIT file (orientation is fixed by hexcp)."""
    cells = set(cells)
    dirs = [((1, 0, 0), [(1, 0, 0), (1, 1, 0), (1, 1, 1), (1, 0, 1)]),
            ((-1, 0, 0), [(0, 0, 0), (0, 0, 1), (0, 1, 1), (0, 1, 0)]),
            ((0, 1, 0), [(0, 1, 0), (0, 1, 1), (1, 1, 1), (1, 1, 0)]),
            ((0, -1, 0), [(0, 0, 0), (1, 0, 0), (1, 0, 1), (0, 0, 1)]),
            ((0, 0, 1), [(0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]),
            ((0, 0, -1), [(0, 0, 0), (0, 1, 0), (1, 1, 0), (1, 0, 0)])]
    pts, quads = {}, []
    for (x, y, z) in sorted(cells):
        for (d, corners) in dirs:
            if (x + d[0], y + d[1], z + d[2]) in cells:
                continue
            q = []
            for (a, b, c) in corners:
                p = (x + a, y + b, z + c)
                q.append(pts.setdefault(p, len(pts) + 1))
            quads.append(q)
    with open(path, "w") as f:
        f.write("MeshVersionFormatted 2\nDimension 3\nVertices\n%d\n" % len(pts))
        for p, _ in sorted(pts.items(), key=lambda kv: kv[1]):
            f.write("%d %d %d 0\n" % p)
        f.write("Quadrilaterals\n%d\n" % len(quads))
        for q in quads:
            f.write("%d %d %d %d 0\n" % tuple(q))
        f.write("End\n")


def random_polycubes(hexcp, count, seed, tmp):
    rng = random.Random(seed)
    out = []
    while len(out) < count:
        k = rng.randint(3, 5)
        cells = [(0, 0, 0)]
        while len(cells) < k:
            x, y, z = rng.choice(cells)
            d = rng.choice([(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)])
            c = (x + d[0], y + d[1], z + d[2])
            if c not in cells:
                cells.append(c)
        path = os.path.join(tmp, "polycube_%d.mesh" % len(out))
        polycube_mesh(cells, path)
        cmd = [hexcp, "info", path]
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode == 0:
            out.append(("polycube_%d (%d cubes)" % (len(out), k), path, k + 2, 2))
        elif p.returncode != 2:  # 2: refused (not a closed 2-manifold); anything else is a failure
            sys.exit("suite.py: FAILED: " + failure(cmd, p))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("hexcp")
    ap.add_argument("--smoke", action="store_true")
    ap.add_argument("--cap", type=float, default=60)
    ap.add_argument("--csv", default="")
    ap.add_argument("--json", default="")
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    tmp = tempfile.mkdtemp()
    if a.smoke:
        instances = [("cube", os.path.join(DATA, "cube.mesh"), 7, 8),
                     ("block_2x1x1", os.path.join(DATA, "block_2x1x1.mesh"), 8, 6),
                     ("pyramid V<=3", os.path.join(DATA, "pyramid.mesh"), 200, 3)]
        instances += random_polycubes(a.hexcp, 1, a.seed, tmp)
        strategies = [s for s in STRATEGIES if s[0] in SMOKE_STRATEGIES]
    else:
        instances = [("spindle V<=16", os.path.join(DATA, "spindle.mesh"), 200, 16),
                     ("pyramid V<=7", os.path.join(DATA, "pyramid.mesh"), 200, 7),
                     ("block_3x1x1", os.path.join(DATA, "block_3x1x1.mesh"), 7, 6),
                     ("block_2x2x1", os.path.join(DATA, "block_2x2x1.mesh"), 8, 6),
                     ("block_2x2x2", os.path.join(DATA, "block_2x2x2.mesh"), 8, 1)]
        instances += random_polycubes(a.hexcp, 4, a.seed, tmp)
        strategies = STRATEGIES
    rows, bad, failed = [], [], []
    for (name, path, h, v) in instances:
        counts = {}
        for (sname, flags) in strategies:
            cmd = [a.hexcp, "search", path, "-H", str(h), "-V", str(v), "--json", "--quiet",
                   "--time-limit", str(a.cap)] + flags
            d, why = run(cmd, a.cap)
            if why:
                failed.append(why)
            row = {"instance": name, "strategy": sname, "max_hexes": h, "max_interior": v,
                   "solutions": d.get("solutions"), "complete": d.get("complete"),
                   "nodes": d.get("nodes"), "failures": d.get("failures"), "time_s": d.get("time_s")}
            rows.append(row)
            print("%-28s %-16s %8s meshes %-9s %12s nodes %8.3f s" % (
                name, sname, row["solutions"],
                "FAILED" if why else "complete" if row["complete"] else "STOPPED",
                row["nodes"], row["time_s"] or 0), flush=True)
            if row["complete"]:
                counts[sname] = row["solutions"]
        if len(set(counts.values())) > 1:
            bad.append((name, counts))
    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
            w.writeheader()
            w.writerows(rows)
    if a.json:
        json.dump(rows, open(a.json, "w"), indent=1)
    for why in failed:
        print("FAILED: %s" % why)
    for (name, counts) in bad:
        print("DISAGREE on %s: %s" % (name, counts))
    if failed or bad:
        sys.exit(1)
    print("all strategies that finished agree on the number of meshes of all %d instances"
          % len(instances))


if __name__ == "__main__":
    main()
