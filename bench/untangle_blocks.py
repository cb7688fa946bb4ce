#!/usr/bin/env python3
"""Untangling the meshes `hexcp search` finds for the bundled blocks, checked
by VTK's own scaled Jacobian (bench/vtk_quality.py, Debian's python3-vtk9).

    python3 bench/untangle_blocks.py HEXCP [--out bench/results/untangle_blocks]
                                           [--rounded] [--smoke]

For each case (a boundary and search limits): every mesh found is written
(Laplacian placement), `hexcp untangle` is run on it, and each untangled mesh
is measured by VTK. A mesh that is not untangled is classed by hexcp's reason:
"no placement" (a corner of boundary vertices only is flat or inverted, so no
placement of the interior vertices exists) or "not found" (the budget ran out).
--rounded also runs each block with its boundary rounded (pushed towards a
sphere and jittered, seeded), so that no two boundary quads are coplanar.
Writes OUT.csv (one row per mesh) and OUT.json (one object per case), and
prints a Markdown table.
"""
import argparse
import csv
import glob
import json
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import vtk_quality  # noqa: E402  (re-executes under /usr/bin/python3 if needed)
from rounded import rounded  # noqa: E402

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples", "data")

# (boundary, -H, -V): the grids' limits plus 4 interior vertices; -H 200 is
# not binding at these V, except for the 2x2x2 block (-H 8, its grid's count:
# -H 200 -V 5 takes longer than this benchmark should).
CASES = [("cube", 200, 4), ("block_2x1x1", 200, 4), ("block_3x1x1", 200, 4),
         ("block_2x2x1", 200, 4), ("block_2x2x2", 8, 5),
         # beyond those limits: more interior vertices
         ("cube", 200, 8), ("block_2x1x1", 200, 8), ("block_3x1x1", 200, 6),
         ("block_2x2x1", 200, 6)]
SMOKE = [("cube", 200, 8), ("block_2x2x1", 12, 4)]


def run_case(hexcp, boundary, hexes, interior, work, label):
    sols = os.path.join(work, label)
    t0 = time.perf_counter()
    out = subprocess.run([hexcp, "search", boundary, "-H", str(hexes), "-V", str(interior),
                          "-o", sols, "--json", "-q", "-t", "2"], capture_output=True, text=True)
    search_s = time.perf_counter() - t0
    found = json.loads(out.stdout.strip().splitlines()[-1])
    rows = []
    for mesh in sorted(glob.glob(os.path.join(sols, "solution-*.mesh"))):
        untangled = mesh[:-5] + ".untangled.mesh"
        res = subprocess.run([hexcp, "untangle", boundary, mesh, "-o", untangled, "--json"],
                             capture_output=True, text=True)
        u = json.loads(res.stdout.strip().splitlines()[-1])
        row = {"case": label, "mesh": os.path.basename(mesh), "hexes": u["after"]["hexes"],
               "laplacian_min": u["before"]["min"], "success": u["success"],
               "min": u["after"]["min"], "median": u["after"]["median"],
               "max": u["after"]["max"], "time_s": u["time_s"], "steps": u["iterations"],
               "boundary_bound": u["boundary_bound"], "vtk_min": None, "vtk_valid": None,
               "outcome": "untangled" if u["success"] else
               ("no placement" if "no placement of the interior" in u["reason"] else "not found")}
        if u["success"]:
            vals = vtk_quality.vtk_scaled_jacobians(untangled)
            row["vtk_min"] = min(vals)
            row["vtk_valid"] = all(0 < v < vtk_quality.COLLAPSED for v in vals)
        rows.append(row)
    return found, search_s, rows


def summary(label, hexes, interior, found, search_s, rows):
    ok = [r for r in rows if r["outcome"] == "untangled"]
    return {"case": label, "H": hexes, "V": interior, "meshes": found["solutions"],
            "complete": found["complete"], "search_s": round(search_s, 3),
            "valid_as_placed": sum(1 for r in rows if r["laplacian_min"] > 1e-9),
            "untangled": len(ok), "vtk_confirms": sum(1 for r in ok if r["vtk_valid"]),
            "no_placement": sum(1 for r in rows if r["outcome"] == "no placement"),
            "not_found": sum(1 for r in rows if r["outcome"] == "not found"),
            "lowest_min": min((r["vtk_min"] for r in ok), default=None),
            "untangle_s": round(sum(r["time_s"] for r in rows), 3),
            "max_untangle_s": round(max((r["time_s"] for r in rows), default=0), 3)}


def markdown(cases):
    head = ("| boundary | -H | -V | meshes | valid as placed | untangled | VTK: all > 0 | "
            "no placement | not found | lowest VTK min | untangle s (max) | search s |")
    lines = [head, "|" + " --- |" * 12]
    for c in cases:
        low = "—" if c["lowest_min"] is None else "%.3f" % c["lowest_min"]
        lines.append("| %s | %d | %d | %d | %d | %d | %d | %d | %d | %s | %.2f (%.2f) | %.1f |" % (
            c["case"], c["H"], c["V"], c["meshes"], c["valid_as_placed"], c["untangled"],
            c["vtk_confirms"], c["no_placement"], c["not_found"], low, c["untangle_s"],
            c["max_untangle_s"], c["search_s"]))
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("hexcp")
    ap.add_argument("--out", default=os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                  "results", "untangle_blocks"))
    ap.add_argument("--rounded", action="store_true", help="also the rounded blocks")
    ap.add_argument("--smoke", action="store_true", help="two small cases, for the tests")
    args = ap.parse_args()
    cases, all_rows = [], []
    with tempfile.TemporaryDirectory() as work:
        todo = [(n, h, v, False) for n, h, v in (SMOKE if args.smoke else CASES)]
        if args.rounded:
            todo += [(n, h, v, True) for n, h, v in (SMOKE if args.smoke else CASES)]
        for name, hexes, interior, round_it in todo:
            boundary = os.path.join(DATA, name + ".mesh")
            label = "%s%s H%d V%d" % (name, " (rounded)" if round_it else "", hexes, interior)
            if round_it:
                boundary = os.path.join(work, name + "-rounded.mesh")
                rounded(os.path.join(DATA, name + ".mesh"), boundary)
            found, search_s, rows = run_case(args.hexcp, boundary, hexes, interior, work,
                                             label.replace(" ", "_"))
            for r in rows:
                r["case"] = label
            cases.append(summary(label, hexes, interior, found, search_s, rows))
            all_rows += rows
            print(markdown(cases[-1:]).splitlines()[-1], file=sys.stderr, flush=True)
    if not args.smoke:
        os.makedirs(os.path.dirname(args.out), exist_ok=True)
        with open(args.out + ".csv", "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(all_rows[0].keys()))
            w.writeheader()
            w.writerows(all_rows)
        with open(args.out + ".json", "w") as f:
            json.dump(cases, f, indent=1)
    print(markdown(cases))
    bad = [r for r in all_rows if r["outcome"] == "untangled" and not r["vtk_valid"]]
    if bad:
        print("VTK DISAGREES: %d untangled meshes are not valid for VTK" % len(bad))
        return 1
    print("untangle benchmark: every untangled mesh is valid for VTK")
    return 0


if __name__ == "__main__":
    sys.exit(main())
