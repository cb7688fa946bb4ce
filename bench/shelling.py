#!/usr/bin/env python3
"""Benchmarks of the shelling engine (thesis Chapter 5), CSV on stdout or --csv.

  bench/shelling.py HEXCP table --to N [--dir DIR] [--greedy]
      builds the table level by level up to N with `hexcp table build --json`,
      one row per level: boundaries up to it, Table 5.1's count, whether they
      agree, the level's time, the build's wall and CPU (user) time, bytes.
  bench/shelling.py HEXCP mesh --table FILE --time-limit S [--weights SC,Q,F ...] BOUNDARY...
      `hexcp mesh --json` on each boundary (with each --weights given, else
      the default): the first mesh and the smallest found within S seconds
      (hexahedra, interior vertices, by flips, buffer, table, when found,
      peak resident memory).
  bench/shelling.py HEXCP shell BOUNDARY -H H -V V
      `hexcp shell --json` with and without dominance detection.
"""
import argparse, csv, json, os, subprocess, sys, tempfile, time

THESIS = {1: 1, 2: 2, 3: 5, 4: 17, 5: 74, 6: 489, 7: 4192, 8: 42676, 9: 476520, 10: 5632488,
          11: 69043690}


def run_json(cmd):
    """Runs cmd; returns (last stdout line as JSON, wall s, CPU user s, peak resident MiB)."""
    with tempfile.TemporaryFile("w+") as out, tempfile.TemporaryFile("w+") as err:
        t0 = time.time()
        p = subprocess.Popen(cmd, stdout=out, stderr=err, text=True)
        _, status, use = os.wait4(p.pid, 0)  # the child's own rusage
        wall = time.time() - t0
        out.seek(0)
        err.seek(0)
        lines = out.read().strip().splitlines()
        if not lines:
            sys.exit(f"{' '.join(cmd)}: no JSON (exit status {status}): {err.read()[-400:]}")
    return json.loads(lines[-1]), wall, use.ru_utime, round(use.ru_maxrss / 1024)


def table(a, w):
    os.makedirs(a.dir, exist_ok=True)
    path = os.path.join(a.dir, f"table{a.to}{'-greedy' if a.greedy else ''}.bin")
    cmd = [a.hexcp, "table", "build", "--max-hexes", str(a.to), "-o", path, "--json"]
    if a.greedy:
        cmd.append("--greedy")
    d, wall, user, peak = run_json(cmd)
    for k in range(1, d["levels"] + 1):
        w.writerow({"n": k, "boundaries": d["up_to_level"][k - 1], "thesis": THESIS.get(k),
                    "agree": d["up_to_level"][k - 1] == THESIS.get(k),
                    "level_time_s": d["level_time_s"][k - 1],
                    "build_wall_s": round(wall, 2) if k == d["levels"] else "",
                    "build_user_s": round(user, 2) if k == d["levels"] else "",
                    "file_bytes": d["file_bytes"] if k == d["levels"] else "",
                    "bytes_per_boundary": round(d["bytes_per_boundary"], 1) if k == d["levels"] else "",
                    "peak_rss_mib": peak if k == d["levels"] else "",
                    "greedy": a.greedy})


def mesh(a, w):
    for b in a.boundaries:
        for weights in a.weights or [""]:
            cmd = [a.hexcp, "mesh", b, "--json", "--quiet", "--no-construct", "--time-limit", str(a.time_limit)]
            if a.table:
                cmd += ["--table", a.table]
            if weights:
                cmd += ["--weights", weights]
            d, wall, user, peak = run_json(cmd)
            w.writerow({"boundary": os.path.basename(b), "weights": weights or "default",
                        "found": d["found"], "hexes": d.get("hexes"),
                        "interior_vertices": d.get("interior_vertices"),
                        "search_hexes": d.get("search_hexes"), "buffer_hexes": d.get("buffer_hexes"),
                        "table_hexes": d.get("table_hexes"), "found_after_s": d.get("found_after_s"),
                        "improvements": d.get("improvements"), "expanded": d["expanded"],
                        "hits": d["hits"], "time_s": d["time_s"], "user_s": round(user, 2),
                        "peak_rss_mib": peak, "table": os.path.basename(a.table or "")})
            if a.csv:
                sys.stderr.write(f"{os.path.basename(b)} {weights or 'default'}: {d.get('hexes')}\n")


def shell(a, w):
    for sym in (True, False):
        cmd = [a.hexcp, "shell", a.boundary, "-H", str(a.H), "-V", str(a.V), "--json", "--quiet"]
        if not sym:
            cmd.append("--no-symmetry")
        d, wall, user, peak = run_json(cmd)
        w.writerow({"boundary": os.path.basename(a.boundary), "H": a.H, "V": a.V, "symmetry": sym,
                    "classes": d["classes"], "nodes": d["nodes"], "dominated": d["dominated"],
                    "duplicates": d["duplicates"], "time_s": d["time_s"]})


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("hexcp")
    sub = ap.add_subparsers(dest="what", required=True)
    t = sub.add_parser("table")
    t.add_argument("--to", type=int, required=True)
    t.add_argument("--dir", default="/tmp")
    t.add_argument("--greedy", action="store_true")
    m = sub.add_parser("mesh")
    m.add_argument("--table", default="")
    m.add_argument("--time-limit", type=float, default=0)
    m.add_argument("--weights", action="append", default=[],
                   help="SC,Q,F for hexcp mesh --weights; repeat for several (default: hexcp's)")
    m.add_argument("boundaries", nargs="+")
    s = sub.add_parser("shell")
    s.add_argument("boundary")
    s.add_argument("-H", type=int, required=True)
    s.add_argument("-V", type=int, required=True)
    for p in (t, m, s):
        p.add_argument("--csv", default="")
    a = ap.parse_args()
    fields = {"table": ["n", "boundaries", "thesis", "agree", "level_time_s", "build_wall_s",
                        "build_user_s", "file_bytes", "bytes_per_boundary", "peak_rss_mib", "greedy"],
              "mesh": ["boundary", "weights", "found", "hexes", "interior_vertices", "search_hexes",
                       "buffer_hexes", "table_hexes", "found_after_s", "improvements", "expanded",
                       "hits", "time_s", "user_s", "peak_rss_mib", "table"],
              "shell": ["boundary", "H", "V", "symmetry", "classes", "nodes", "dominated",
                        "duplicates", "time_s"]}[a.what]
    out = open(a.csv, "w", newline="") if a.csv else sys.stdout
    w = csv.DictWriter(out, fieldnames=fields)
    w.writeheader()
    {"table": table, "mesh": mesh, "shell": shell}[a.what](a, w)


if __name__ == "__main__":
    main()
