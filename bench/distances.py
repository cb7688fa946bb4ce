#!/usr/bin/env python3
"""Gecode's recomputation distances (copy distance c_d, adaptive distance a_d) against time, on
one thread, pinned to one CPU: each setting is run in turn, --runs rounds, the fastest kept.

  bench/distances.py HEXCP [--runs 3] [--cpu N] [--csv OUT.csv] [--json OUT.json]

Instances: the pyramid at V <= 9 (H 200) and at H <= 10 (V 200), the spindle at V <= 19 (H 200).
Settings: c_d in 1, 2, 4, 8, 16, 32 with a_d = 2, then a_d in 1, 4, 8 with c_d = 2. The node counts
do not change with the distances (the same tree); only the time does.
"""
import argparse, json, os, shutil, subprocess

from results_io import write_rows

DATA = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "examples", "data")
INSTANCES = [("pyramid V<=9", "pyramid.mesh", 200, 9), ("pyramid H<=10", "pyramid.mesh", 10, 200),
             ("spindle V<=19", "spindle.mesh", 200, 19)]
SETTINGS = [(c, 2) for c in (1, 2, 4, 8, 16, 32)] + [(2, a) for a in (1, 4, 8)]


def run(hexcp, cpu, path, h, v, cd, ad):
    cmd = (["taskset", "-c", cpu] if shutil.which("taskset") else []) + [
        hexcp, "search", path, "-H", str(h), "-V", str(v), "-t", "1", "-q", "--json", "--progress", "0",
        "--copy-distance", str(cd), "--adaptive-distance", str(ad)]
    p = subprocess.run(cmd, capture_output=True, text=True, check=True)
    return json.loads(p.stdout.strip().splitlines()[-1])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("hexcp")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--cpu", default="0")
    ap.add_argument("--csv", default="")
    ap.add_argument("--json", default="")
    a = ap.parse_args()
    best = {}
    for _ in range(a.runs):
        for name, mesh, h, v in INSTANCES:
            for cd, ad in SETTINGS:
                d = run(a.hexcp, a.cpu, os.path.join(DATA, mesh), h, v, cd, ad)
                k = (name, cd, ad)
                if k not in best or d["time_s"] < best[k]["time_s"]:
                    best[k] = {"instance": name, "copy_distance": cd, "adaptive_distance": ad,
                               "nodes": d["nodes"], "time_s": round(d["time_s"], 3),
                               "state_copies": d.get("state_copies")}
    rows = list(best.values())
    for name, _, _, _ in INSTANCES:
        ref = best[(name, 2, 2)]["time_s"]
        for r in rows:
            if r["instance"] == name:
                r["time_vs_default"] = round(r["time_s"] / ref, 3)
    for r in rows:
        print(r)
    write_rows(rows, a.csv, a.json)

if __name__ == "__main__":
    main()
