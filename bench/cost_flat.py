#!/usr/bin/env python3
"""Per-node cost and bytes copied per clone against the limits: the same tree
searched with a limit that does not bind raised, and levels of V side by side.

  bench/cost_flat.py HEXCP [--runs 3] [--cpu N] [--csv OUT.csv] [--json OUT.json]

Rows: Schneiders' pyramid at V <= 9 with H <= 30, 60, 200 (the tree is the same: only the limit
grows), the same with --no-label-bound (labels nb + V and the slots of the pair bound), and
H <= 200 at V <= 7..10. Each run on one thread, pinned to CPU --cpu (default 0, taskset) under /usr/bin/time;
the fastest of --runs is kept. Columns: nodes, seconds, microseconds per node, state bytes per
copy (hexcp's JSON), state copies, peak memory.
"""
import argparse, json, os, shutil, subprocess, tempfile

from results_io import write_rows

DATA = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "examples", "data")


CPU = "0"


def run(hexcp, h, v, flags):
    tf = tempfile.NamedTemporaryFile(delete=False)
    tf.close()
    cmd = ["/usr/bin/time", "-f", "%M", "-o", tf.name]
    if shutil.which("taskset"):
        cmd += ["taskset", "-c", CPU]
    cmd += [hexcp, "search", os.path.join(DATA, "pyramid.mesh"), "-H", str(h), "-V", str(v), "-t", "1", "-q",
            "--json"] + flags
    p = subprocess.run(cmd, capture_output=True, text=True, check=True)
    d = json.loads(p.stdout.strip().splitlines()[-1])
    d["peak_kib"] = int(open(tf.name).read().split()[-1])
    os.unlink(tf.name)
    return d


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("hexcp")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--cpu", default="0", help="the CPU the runs are pinned to")
    ap.add_argument("--csv", default="")
    ap.add_argument("--json", default="")
    a = ap.parse_args()
    global CPU
    CPU = a.cpu
    cases = [(h, 9, []) for h in (30, 60, 200)] + [(h, 9, ["--no-label-bound"]) for h in (30, 60, 200)]
    cases += [(200, v, []) for v in (7, 8, 10)]
    rows = []
    for h, v, flags in cases:
        best = None
        for _ in range(a.runs):
            d = run(a.hexcp, h, v, flags)
            if best is None or d["time_s"] < best["time_s"]:
                best = d
        row = {"H": h, "V": v, "flags": " ".join(flags), "slots": best["slots"], "nodes": best["nodes"],
               "time_s": round(best["time_s"], 3), "us_per_node": round(1e6 * best["time_s"] / best["nodes"], 3),
               "state_bytes_per_copy": best.get("state_bytes_per_copy"), "state_copies": best.get("state_copies"),
               "peak_kib": best["peak_kib"]}
        rows.append(row)
        print(row, flush=True)
    write_rows(rows, a.csv, a.json)

if __name__ == "__main__":
    main()
