#!/usr/bin/env python3
"""The effect of rules or options on the search tree, level by level: each
level is run once per variant, in turn, on one thread, and the nodes, time
and solutions (and classes, where reported) are recorded side by side.

  bench/rule_gain.py HEXCP BOUNDARY --by interior|hexes --from A --to B
        --variant NAME=FLAGS [--variant NAME=FLAGS ...] [--cap SECONDS]
        [--hexes-limit 200] [--interior-limit 200] [--csv OUT.csv] [--json OUT.json]

Example (the manifold rule on the pyramid by V):
  bench/rule_gain.py build/hexcp examples/data/pyramid.mesh --by interior --from 6 --to 9 \\
      --variant with= --variant without=--no-manifold --csv bench/results/manifold-pyramid-V.csv

--by interior: -H --hexes-limit, -V = level; --by hexes: -H = level, -V --interior-limit.
A variant whose run at a level reaches --cap is not run at the next levels; the
others go on. The first variant is the reference of the node and time ratios.
"""
import argparse, csv, json, subprocess, sys, time


def run(hexcp, boundary, h, v, flags, cap):
    cmd = [hexcp, "search", boundary, "-H", str(h), "-V", str(v), "-t", "1", "-q", "--json"] + flags
    t0 = time.time()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=cap)
    except subprocess.TimeoutExpired:
        return {"complete": False, "wall_s": cap, "timeout": True}
    if p.returncode != 0:
        sys.exit(f"rule_gain: {' '.join(cmd)} exited {p.returncode}: {p.stderr[-400:]}")
    d = json.loads(p.stdout.strip().splitlines()[-1])
    d["wall_s"] = time.time() - t0
    return d


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("hexcp"); ap.add_argument("boundary")
    ap.add_argument("--by", choices=["interior", "hexes"], required=True)
    ap.add_argument("--from", dest="lo", type=int, required=True)
    ap.add_argument("--to", dest="hi", type=int, required=True)
    ap.add_argument("--variant", action="append", required=True, help="NAME=FLAGS (space-separated)")
    ap.add_argument("--cap", type=float, default=600)
    ap.add_argument("--hexes-limit", type=int, default=200)
    ap.add_argument("--interior-limit", type=int, default=200)
    ap.add_argument("--csv", default=""); ap.add_argument("--json", default="")
    a = ap.parse_args()
    variants = [(s.split("=", 1)[0], s.split("=", 1)[1].split()) for s in a.variant]
    fields = ["boundary", "by", "level", "variant", "flags", "complete", "solutions", "classes", "nodes",
              "time_s", "node_ratio", "time_ratio"]
    rows, capped = [], set()
    out = open(a.csv, "w", newline="") if a.csv else None
    w = csv.DictWriter(out or sys.stdout, fieldnames=fields)
    w.writeheader()
    for level in range(a.lo, a.hi + 1):
        h, v = (a.hexes_limit, level) if a.by == "interior" else (level, a.interior_limit)
        ref = None
        for name, flags in variants:
            if name in capped:
                continue
            d = run(a.hexcp, a.boundary, h, v, flags, a.cap)
            done = d.get("complete", False)
            if not done:
                capped.add(name)
            row = {"boundary": a.boundary, "by": a.by, "level": level, "variant": name, "flags": " ".join(flags),
                   "complete": done, "solutions": d.get("solutions"), "classes": d.get("classes"),
                   "nodes": d.get("nodes"), "time_s": round(d.get("time_s", d["wall_s"]), 3)}
            if ref is None:
                ref = row
            elif done and ref["complete"] and row["nodes"]:
                row["node_ratio"] = round(ref["nodes"] / row["nodes"], 3)
                row["time_ratio"] = round(ref["time_s"] / max(row["time_s"], 1e-3), 3)
            rows.append(row)
            w.writerow(row)
            (out or sys.stdout).flush()
        if len(capped) == len(variants):
            break
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"command": sys.argv, "date": time.strftime("%Y-%m-%d %H:%M:%S"), "rows": rows}, f, indent=1)


if __name__ == "__main__":
    main()
