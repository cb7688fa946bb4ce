#!/usr/bin/env python3
"""Exhaust a boundary level by level with `hexcp search` and record the statistics.

  bench/search_levels.py HEXCP BOUNDARY --by interior|hexes --from A --to B
                         [--threads 1,2] [--cap SECONDS] [--csv OUT] [-- EXTRA hexcp flags]

--by interior: -H --hexes-limit (default 200), -V = level.
--by hexes:    -H = level, -V --interior-limit (default 8 * level, not binding).
Stops after the first level whose run hits --cap (that run is recorded with complete=false).
Writes one CSV row per (level, threads) and prints it as it goes.
"""
import argparse, csv, json, os, subprocess, sys, time

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("hexcp"); ap.add_argument("boundary")
    ap.add_argument("--by", choices=["interior", "hexes"], default="interior")
    ap.add_argument("--from", dest="lo", type=int, default=0)
    ap.add_argument("--to", dest="hi", type=int, default=30)
    ap.add_argument("--threads", default="1")
    ap.add_argument("--cap", type=float, default=600)
    ap.add_argument("--hexes-limit", type=int, default=200)
    ap.add_argument("--interior-limit", type=int, default=0)
    ap.add_argument("--csv", default="")
    argv = sys.argv[1:]
    extra = argv[argv.index("--") + 1:] if "--" in argv else []
    a = ap.parse_args(argv[:argv.index("--")] if "--" in argv else argv)
    a.extra = extra
    rows = []
    fields = ["boundary", "by", "level", "threads", "solutions", "complete", "nodes", "failures",
              "max_depth", "time_s", "slots", "rules", "extra"]
    out = open(a.csv, "w", newline="") if a.csv else None
    w = csv.DictWriter(out or sys.stdout, fieldnames=fields)
    w.writeheader()
    threads = [int(t) for t in a.threads.split(",")]
    for level in range(a.lo, a.hi + 1):
        capped = False
        for t in threads:
            h, v = (a.hexes_limit, level) if a.by == "interior" else (level, a.interior_limit or 8 * level)
            cmd = [a.hexcp, "search", a.boundary, "-H", str(h), "-V", str(v), "-t", str(t),
                   "--json", "--quiet", "--time-limit", str(a.cap)] + a.extra
            p = subprocess.run(cmd, capture_output=True, text=True)
            last = p.stdout.strip().splitlines()[-1] if p.stdout.strip() else "{}"
            d = json.loads(last)
            row = {"boundary": os.path.basename(a.boundary), "by": a.by, "level": level, "threads": t,
                   "solutions": d.get("solutions"), "complete": d.get("complete"),
                   "nodes": d.get("nodes"), "failures": d.get("failures"),
                   "max_depth": d.get("max_depth"), "time_s": d.get("time_s"),
                   "slots": d.get("slots"), "rules": " ".join(d.get("rules", [])),
                   "extra": " ".join(a.extra)}
            w.writerow(row)
            (out or sys.stdout).flush()
            if out:
                print(row, file=sys.stderr, flush=True)
            if not d.get("complete", False):
                capped = True
        if capped:
            break

if __name__ == "__main__":
    main()
