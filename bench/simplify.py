#!/usr/bin/env python3
"""`hexcp simplify` on the largest meshes at hand: the step log beside the thesis's Table 6.1 (4.2, 6.1).

  bench/simplify.py HEXCP --table FILE [--trapezohedra 5..10] [--mesh-time S] [--constructed NAMES]
                    [--time-limit S] [-t T] [--seed N] [--dir DIR] [--csv F] [--json F] [--steps F]
                    [--smoke]

Inputs: the n-gonal trapezohedra (2n kites) as `hexcp mesh --no-construct` meshes them in --mesh-time
seconds with the table, simplified combinatorially (--geometry none: their meshes have no valid
placement); and the meshes `hexcp construct` gives the bundled boundaries in --constructed (66
hexahedra per quad), simplified with --geometry keep when the construction is untangled, else none.
Each simplification runs --time-limit seconds on -t workers (with the table, for the shelling search
of the cavities the exhaustive search does not remesh); `hexcp check --topology` judges the
result. One row per input (hexahedra before and after, the reduction, when the last step came, the
counts of cavities); --steps writes every step (Table 6.1's columns) as CSV. --smoke: the trapezohedron n = 5 alone, its first mesh (a table of 6
hexahedra built in DIR), simplified for 5 s.
"""
import argparse, json, os, subprocess, sys, tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts"))
from results_io import write_rows  # noqa: E402
from trapezohedra import write_trapezohedron  # noqa: E402

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples", "data")
# The thesis's figures: Table 6.1 (Yamakawa and Shimada's 88-element pyramid to 66 in a few minutes)
# and the census's maxima for the trapezohedra it names (5.4).
THESIS = {"trapezohedron_8": "67 (census, 5.4)", "trapezohedron_10": "72 (census, 5.4)",
          "trapezohedron_4": "40 (6.1)"}


def last_json(p, cmd):
    lines = p.stdout.strip().splitlines()
    if not lines:
        sys.exit(f"{' '.join(cmd)}: exit {p.returncode}, no output: {p.stderr[-400:]}")
    return json.loads(lines[-1])


def mesh_trapezohedron(a, n, d):
    path = write_trapezohedron(d, n, "bench/simplify.py")
    out = os.path.join(d, f"mesh_{n}")
    cmd = [a.hexcp, "mesh", path, "--table", a.table, "--time-limit", str(a.mesh_time), "-o", out,
           "--overwrite", "--json", "--quiet", "--no-construct"]
    m = last_json(subprocess.run(cmd, capture_output=True, text=True), cmd)
    if not m["found"]:
        return None
    return path, os.path.join(out, "mesh.mesh"), "none"


def construct(a, name, d):
    boundary = os.path.join(DATA, name + ".mesh")
    out = os.path.join(d, f"{name}_constructed.mesh")
    cmd = [a.hexcp, "construct", boundary, "-o", out, "--json"]
    c = last_json(subprocess.run(cmd, capture_output=True, text=True), cmd)
    return boundary, out, "keep" if c.get("untangled") else "none"


def simplify(a, name, boundary, mesh, geometry, d):
    out = os.path.join(d, f"{name}_simplified.mesh")
    cmd = [a.hexcp, "simplify", boundary, mesh, "-o", out, "--time-limit", str(a.time_limit), "-t",
           str(a.threads), "--seed", str(a.seed), "--geometry", geometry, "--ball-max-hexes", "0", "--json", "-q"]
    if a.table and not a.smoke:
        cmd += ["--table", a.table]  # the shelling search for the cavities the exhaustive one does not remesh
    p = subprocess.run(cmd, capture_output=True, text=True)
    s = last_json(p, cmd)
    c = subprocess.run([a.hexcp, "check", boundary, out, "--topology"], capture_output=True, text=True)
    before, after = s["hexes_before"], s["hexes"]
    row = {"input": name, "geometry": geometry, "hexes_before": before, "hexes_after": after,
           "reduction_pct": round(100.0 * (before - after) / before, 1), "interior_vertices": s["interior_vertices"],
           "steps": s["replaced"], "by_shelling": s["by_shelling"], "last_step_s": s["steps"][-1]["at_s"] if s["steps"] else None,
           "searched": s["searched"], "exhausted": s["exhausted"], "timed_out": s["timed_out"],
           "undone": s["undone"], "context_failures": s["context_failures"], "time_s": s["time_s"],
           "min_scaled_jacobian": s.get("quality", {}).get("min"), "ball": "a 3-ball: yes" in c.stdout,
           "valid": c.returncode == 0, "thesis": THESIS.get(name, "")}
    steps = [dict(input=name, **st) for st in s["steps"]]
    return row, steps


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("hexcp")
    ap.add_argument("--table", default="")
    ap.add_argument("--trapezohedra", default="5..10", help="A..B, or 'none'")
    ap.add_argument("--mesh-time", type=float, default=60)
    ap.add_argument("--constructed", default="cube,spindle,pyramid", help="bundled boundaries, or 'none'")
    ap.add_argument("--time-limit", type=float, default=600)
    ap.add_argument("-t", "--threads", type=int, default=2)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--dir", default="")
    ap.add_argument("--csv", default="")
    ap.add_argument("--json", default="")
    ap.add_argument("--steps", default="")
    ap.add_argument("--smoke", action="store_true")
    a = ap.parse_args()
    if a.smoke:
        a.trapezohedra, a.constructed, a.time_limit, a.mesh_time = "5..5", "none", 5, 0
    with tempfile.TemporaryDirectory() as tmp:
        d = a.dir or tmp
        os.makedirs(d, exist_ok=True)
        if not a.table:
            if not a.smoke and a.trapezohedra != "none":
                sys.exit("need --table (hexcp table build --max-hexes 9 -o FILE)")
            a.table = os.path.join(d, "table6.bin")
            subprocess.run([a.hexcp, "table", "build", "--max-hexes", "6", "-o", a.table, "--json"], check=True,
                           capture_output=True)
        cases = []
        if a.trapezohedra != "none":
            lo, hi = (int(x) for x in a.trapezohedra.split(".."))
            for n in range(lo, hi + 1):
                c = mesh_trapezohedron(a, n, d)
                if c:
                    cases.append((f"trapezohedron_{n}",) + c)
        if a.constructed != "none":
            for name in a.constructed.split(","):
                cases.append((f"{name}_constructed",) + construct(a, name, d))
        rows, steps = [], []
        for name, boundary, mesh, geometry in cases:
            row, st = simplify(a, name, boundary, mesh, geometry, d)
            rows.append(row)
            steps += st
            print(f"{name}: {row['hexes_before']} -> {row['hexes_after']} hexahedra (-{row['reduction_pct']} %), "
                  f"{row['steps']} steps, valid {row['valid']}, ball {row['ball']}", file=sys.stderr)
    write_rows(rows, a.csv, a.json)
    write_rows(steps, a.steps, "")
    if not a.csv:
        for r in rows:
            print(",".join(str(r[k]) for k in r))
    ok = all(r["valid"] for r in rows)
    print(f"simplify: {len(rows)} meshes, " + ("every result valid" if ok else "NOT every result valid"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
