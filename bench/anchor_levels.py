#!/usr/bin/env python3
"""hexcp against the hand-written anchor backtracker, level by level, on one core.

  bench/anchor_levels.py HEXCP [--anchor BIN] [--series NAME,...] [--cap SECONDS] [--cpu N]
                         [--out PREFIX] [--smoke] [-- EXTRA hexcp flags]

Series (thesis 4.1.4): pyramid-V (Schneiders' pyramid, -H 200 -V level), pyramid-H (-H level
-V 200), spindle-V, spindle-H. For each level, hexcp (-t 1) and the anchor run one after the
other, in turn first, both pinned to CPU 0 (taskset), each under /usr/bin/time for CPU time and
peak memory. A series stops after the first level where either run takes longer than --cap
seconds (default 600; the run is killed at 2 x cap and recorded incomplete).

The anchor is ../shared/anchor/hexenum.cpp beside the project (see its README), built with
g++ -O3 -march=native into the build folder of HEXCP unless --anchor names a binary. Without it
the anchor's columns stay empty and the script says so. It is a measuring stick, not part of
hexcp: nothing in the project needs it.

Writes PREFIX.csv (one row per level and program) and PREFIX.json (the rows, the machine, the
ratios per level: time ratio, node ratio, growth per level, microseconds per node), and
PREFIX.svg (time per level, log scale, both programs) when gnuplot is there.
"""
import argparse, csv, json, os, platform, re, shutil, subprocess, sys, tempfile, time

SERIES = {
    "pyramid-V": ("pyramid.mesh", "V", 5),
    "pyramid-H": ("pyramid.mesh", "H", 5),
    "spindle-V": ("spindle.mesh", "V", 14),
    "spindle-H": ("spindle.mesh", "H", 8),
}


def limits(by, level):
    return (200, level) if by == "V" else (level, 200)


def anchor_binary(hexcp, given):
    if given:
        return given if os.path.exists(given) else None
    src = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "shared", "anchor", "hexenum.cpp")
    if not os.path.exists(src):
        return None
    out = os.path.join(os.path.dirname(os.path.abspath(hexcp)), "hexenum")
    if not os.path.exists(out) or os.path.getmtime(out) < os.path.getmtime(src):
        subprocess.run(["g++", "-O3", "-march=native", "-std=c++17", "-o", out, src], check=True)
    return out


CPU = "0"  # --cpu


def timed(cmd, cap):
    """Runs cmd pinned to CPU --cpu (default 0) under /usr/bin/time; returns (json of the last stdout line, cpu s,
    wall s, peak KiB, finished)."""
    tf = tempfile.NamedTemporaryFile(delete=False)
    tf.close()
    full = ["/usr/bin/time", "-f", "%U %S %M", "-o", tf.name]
    if shutil.which("taskset"):
        full += ["taskset", "-c", CPU]
    t0 = time.time()
    try:
        p = subprocess.run(full + cmd, capture_output=True, text=True, timeout=2 * cap)
        out, finished = p.stdout, True
    except subprocess.TimeoutExpired as e:
        out, finished = (e.stdout or b"").decode() if isinstance(e.stdout, bytes) else (e.stdout or ""), False
    wall = time.time() - t0
    u = s = m = 0.0
    try:
        u, s, m = (float(x) for x in open(tf.name).read().split()[-3:])
    except (ValueError, OSError):
        pass
    os.unlink(tf.name)
    last = out.strip().splitlines()[-1] if out.strip() else "{}"
    try:
        d = json.loads(last)
    except json.JSONDecodeError:
        d = {}
    return d, u + s, wall, m, finished and bool(d.get("complete", False))


def run_level(a, anchor, name, by, level, first_anchor):
    boundary = os.path.join(a.data, SERIES[name][0])
    h, v = limits(by, level)
    hexcp_cmd = [a.hexcp, "search", boundary, "-H", str(h), "-V", str(v), "-t", "1", "--json", "-q",
                 "--progress", "0", "--time-limit", str(2 * a.cap)] + a.extra
    order = [("anchor", anchor), ("hexcp", None)] if first_anchor else [("hexcp", None), ("anchor", anchor)]
    rows = []
    for prog, binary in order:
        if prog == "anchor" and not binary:
            continue
        cmd = hexcp_cmd if prog == "hexcp" else [binary, boundary, "-H", str(h), "-V", str(v),
                                                   "--time-limit", str(int(2 * a.cap))]
        d, cpu, wall, peak, done = timed(cmd, a.cap)
        rows.append({"series": name, "level": level, "program": prog, "H": h, "V": v,
                     "solutions": d.get("solutions"), "nodes": d.get("nodes"), "complete": done,
                     "cpu_s": round(cpu, 3), "wall_s": round(wall, 3), "peak_kib": int(peak),
                     "state_bytes_per_copy": d.get("state_bytes_per_copy", "")})
        print(rows[-1], file=sys.stderr, flush=True)
    return rows


def ratios(rows):
    """Per series and level: hexcp/anchor cpu time and nodes, growth, us per node."""
    by = {}
    for r in rows:
        by.setdefault((r["series"], r["level"]), {})[r["program"]] = r
    out, prev = [], {}
    for (series, level), progs in sorted(by.items()):
        x, y = progs.get("hexcp"), progs.get("anchor")
        e = {"series": series, "level": level}
        for tag, r in (("hexcp", x), ("anchor", y)):
            if not r or not r["complete"] or not r["nodes"]:
                continue
            p = prev.get((series, tag))
            if p:
                e[tag + "_growth"] = round(r["nodes"] / p, 3)
            prev[(series, tag)] = r["nodes"]
            e[tag + "_us_per_node"] = round(1e6 * r["cpu_s"] / r["nodes"], 4)
        if x and y and x["complete"] and y["complete"] and y["cpu_s"] > 0:
            e["time_ratio"] = round(x["cpu_s"] / y["cpu_s"], 3)
            e["node_ratio"] = round(x["nodes"] / y["nodes"], 4)
        out.append(e)
    return out


def plot(prefix, rows):
    if not shutil.which("gnuplot"):
        print("gnuplot not found: no plot", file=sys.stderr)
        return
    tmp = tempfile.mkdtemp()
    plots = []
    for k, series in enumerate(sorted({r["series"] for r in rows})):
        for prog in ("hexcp", "anchor"):
            pts = [r for r in rows if r["series"] == series and r["program"] == prog and r["complete"]]
            if not pts:
                continue
            dat = os.path.join(tmp, "%d%s.dat" % (k, prog))
            with open(dat, "w") as f:
                for r in pts:
                    f.write("%d %g\n" % (r["level"], max(r["cpu_s"], 1e-3)))
            plots.append("'%s' using 1:2 with linespoints title '%s %s'" % (dat, series, prog))
    gp = os.path.join(tmp, "p.gp")
    open(gp, "w").write("set terminal svg size 900,500 dynamic\nset output '%s.svg'\nset logscale y\n"
                        "set grid\nset key top left\nset xlabel 'level (V or H)'\nset ylabel 'CPU s'\n"
                        "plot %s\n" % (prefix, ", ".join(plots)))
    subprocess.run(["gnuplot", gp], check=True)


def machine():
    cpu = ""
    try:
        cpu = re.search(r"model name\s*:\s*(.*)", open("/proc/cpuinfo").read()).group(1)
    except (OSError, AttributeError):
        pass
    return {"nproc": os.cpu_count(), "cpu": cpu, "platform": platform.platform(),
            "date": time.strftime("%Y-%m-%d %H:%M")}


def main():
    argv = sys.argv[1:]
    extra = argv[argv.index("--") + 1:] if "--" in argv else []
    ap = argparse.ArgumentParser()
    ap.add_argument("hexcp")
    ap.add_argument("--anchor", default="")
    ap.add_argument("--series", default=",".join(SERIES))
    ap.add_argument("--cap", type=float, default=600)
    ap.add_argument("--out", default="bench/results/anchor_levels")
    ap.add_argument("--smoke", action="store_true", help="two small levels of one series")
    ap.add_argument("--cpu", default="0", help="the CPU both programs are pinned to (two series can run "
                    "at once on two CPUs)")
    a = ap.parse_args(argv[:argv.index("--")] if "--" in argv else argv)
    global CPU
    CPU = a.cpu
    a.extra = extra
    a.data = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples", "data")
    anchor = anchor_binary(a.hexcp, a.anchor)
    if not anchor:
        print("note: no anchor (../shared/anchor/hexenum.cpp not found): hexcp alone", file=sys.stderr)
    rows, turn = [], False
    for name in a.series.split(","):
        _, by, start = SERIES[name]
        for level in range(start, start + (2 if a.smoke else 40)):
            level_rows = run_level(a, anchor, name, by, level, turn)
            turn = not turn
            rows += level_rows
            if any(not r["complete"] or r["cpu_s"] > a.cap for r in level_rows):
                break
        if a.smoke:
            break
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    with open(a.out + ".csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    summary = {"machine": machine(), "anchor": bool(anchor), "extra": extra, "rows": rows, "ratios": ratios(rows)}
    json.dump(summary, open(a.out + ".json", "w"), indent=1)
    for e in summary["ratios"]:
        print(json.dumps(e))
    plot(a.out, rows)
    print("anchor levels: %d rows in %s.csv" % (len(rows), a.out))


if __name__ == "__main__":
    main()
