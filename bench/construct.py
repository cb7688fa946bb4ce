#!/usr/bin/env python3
"""Times `hexcp construct` on the cube with k x k grids on its faces (6 k^2 quads;
bench/subdivided_cube.py writes them): wall time and peak memory of the whole
command (read, construct, check, write the .mesh), the construction's and the
check's own times from its --json, and the constant c = H / n. One row per size.

  bench/construct.py HEXCP [--k 10,20,41,129] [--csv OUT.csv] [--json OUT.json]
                           [--geometry place] [--workdir DIR]
"""
import argparse, json, os, subprocess, sys, tempfile, time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from results_io import write_rows  # noqa: E402
from subdivided_cube import write_cube  # noqa: E402


def run(hexcp, k, workdir, geometry):
    src, out = os.path.join(workdir, f"cube{k}.mesh"), os.path.join(workdir, f"c{k}.mesh")
    write_cube(k, src)
    cmd = ["/usr/bin/time", "-f", "%e %M", hexcp, "construct", src, "-o", out, "--geometry", geometry,
           "--ball-max-hexes", "0", "--json"]
    t0 = time.time()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.time() - t0
    if p.returncode != 0:
        raise SystemExit(f"k={k}: hexcp construct exited {p.returncode}: {p.stderr.strip()[-400:]}")
    j = json.loads(p.stdout.strip().splitlines()[-1])
    elapsed, rss_kb = p.stderr.strip().splitlines()[-1].split()
    size = os.path.getsize(out)
    os.remove(out)
    return {"k": k, "quads": j["quads"], "hexes": j["hexes"], "vertices": j["vertices"],
            "constant": round(j["constant"], 3), "valid": j["valid"], "wall_s": round(wall, 3),
            "time_elapsed_s": float(elapsed), "max_rss_mb": round(int(rss_kb) / 1024, 1),
            "construct_s": round(j["construct_s"], 4), "check_s": round(j["check_s"], 3),
            "file_mb": round(size / 2**20, 1)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("hexcp")
    ap.add_argument("--k", default="10,20,41,129")
    ap.add_argument("--geometry", default="place")
    ap.add_argument("--csv", default="")
    ap.add_argument("--json", default="")
    ap.add_argument("--workdir", default="")
    a = ap.parse_args()
    workdir = a.workdir or tempfile.mkdtemp(prefix="hexcp-construct-")
    rows = []
    for k in (int(x) for x in a.k.split(",")):
        rows.append(run(a.hexcp, k, workdir, a.geometry))
        print(",".join(f"{key}={val}" for key, val in rows[-1].items()), flush=True)
    write_rows(rows, a.csv, a.json)
    return 0


if __name__ == "__main__":
    sys.exit(main())
