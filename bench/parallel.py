#!/usr/bin/env python3
"""Benchmark the parallel and distributed search on one instance and level, and check agreement.

  bench/parallel.py HEXCP [BOUNDARY] [-H H] [-V V] [--split K] [--repeats R] [--max-threads T]
                    [--mpi-ranks N1,N2,...|none] [--cap SECONDS] [--csv OUT.csv] [--json OUT.json]
                    [--only KIND,...] [--keep-work-dirs] [--smoke] [-- EXTRA hexcp flags]

Defaults: examples/data/pyramid.mesh -H 200 -V 11 (about a minute single-threaded on a 2-core
machine), K = 64, R = 3, T = nproc, MPI ranks 2..T+1. Measures `hexcp search BOUNDARY -H H -V V`:
  plain       -t 1: the sequential DFS, the baseline;
  split       -t T --split K --parallel threads|processes, T = 2..max: the breadth-first split
              into >= K*T subproblems, solved on T threads of one process or T forked worker
              processes (at T = 1 hexcp runs the plain DFS, so the table shows plain there);
  gecode      -t T --parallel gecode, T = 2..max: Gecode's work-stealing parallel DFS (the copy
              with its termination race fixed, search/gecode_par/);
  decomposed  -t T --split K --work-dir DIR [--parallel threads|processes], T = 1..max: the same
              split with a journal (each subproblem replayed from an archived path, its record
              appended to DIR/journal);
  mpi         mpirun -np N --oversubscribe hexcp ... --mpi --split K --work-dir DIR, N in the ranks
              list (rank 0 is the master and solves nothing: N-1 workers). Skipped with a message if
              mpirun is missing, if `hexcp --version` says "MPI search (search --mpi): off", or with
              --mpi-ranks none.
Runs are interleaved (repeat r of every configuration before repeat r+1: the machine is shared and
noisy) and summarised by the median over repeats. Wall time is measured here (process start to
exit, including mpirun's start-up); hexcp's own time_s is kept too. Speed-up = median wall time of
plain / median wall time of the run; efficiency = speed-up / workers (threads, or N-1 ranks).

Every run must be complete and report the solutions and nodes of the baseline; the journal of every
decomposed or MPI run must hold one record per subproblem whose nodes, with the expansion's (DIR/plan
line 3), add up to the run's nodes. Any disagreement is printed as DISAGREE and the exit status is 1.
From the journals: per run the expansion (plan) time and the spread of subproblem times (field 7,
microseconds): count, min, median, p90, p99 (nearest rank), max, max/median, and the share of the
summed subproblem time taken by the largest 1 % of subproblems (ceil(count/100) of them).

Writes bench/results/parallel-<instance>-H<h>-V<v>.csv (one row per run) and .json (everything:
machine, command, runs, summary, subproblem spreads, disagreements) unless --csv/--json say
otherwise ("-" = do not write), and prints a Markdown section for docs/benchmarks/parallel.md. --smoke runs
examples/data/block_3x1x1.mesh -H 12 -V 6, one repeat, T <= 2, MPI with 3 ranks if available, in a
few seconds, writes no files unless asked, and prints "parallel benchmark: all runs agree" when
everything agrees (for the test suite).
"""
import argparse, csv, json, math, os, shlex, shutil, statistics, subprocess, sys, tempfile, time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "examples", "data")
RESULTS = os.path.join(ROOT, "bench", "results")
MPI_OFF = "MPI search (search --mpi): off"


def machine(hexcp):
    """Date, commit, nproc, CPU model and hexcp's version, for the report."""
    def out(cmd):
        try:
            return subprocess.run(cmd, capture_output=True, text=True, timeout=30).stdout.strip()
        except (OSError, subprocess.SubprocessError):
            return ""
    commit = out(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"]) or "unknown"
    if out(["git", "-C", ROOT, "status", "--porcelain", "--untracked-files=no"]):
        commit += " (with local changes)"
    cpu = "unknown"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {"date": time.strftime("%Y-%m-%d %H:%M"), "commit": commit,
            "nproc": os.cpu_count() or 1, "cpu": cpu, "hexcp_version": out([hexcp, "--version"])}


def mpi_env():
    env = dict(os.environ)
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        env["OMPI_ALLOW_RUN_AS_ROOT"] = "1"
        env["OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"] = "1"
    return env


def read_plan_expansion(d):
    """(nodes, failures, time_s) of the expansion from DIR/plan line 3, or None."""
    try:
        with open(os.path.join(d, "plan")) as f:
            lines = [next(f) for _ in range(3)]
        w = lines[2].split()
        if w[0] != "expansion":
            return None
        return {"nodes": int(w[1]), "failures": int(w[2]), "time_s": int(w[5]) / 1e6}
    except (OSError, StopIteration, IndexError, ValueError):
        return None


def read_journal(d):
    """Per finished subproblem (id, nodes, time_s) from DIR/journal (records start with "done")."""
    recs = []
    try:
        with open(os.path.join(d, "journal")) as f:
            for line in f:
                w = line.split(None, 8)
                if len(w) >= 8 and w[0] == "done":
                    recs.append((int(w[1]), int(w[2]), int(w[6]) / 1e6))
    except (OSError, ValueError):
        pass
    return recs


def nearest_rank(xs, p):
    return xs[max(0, math.ceil(p / 100 * len(xs)) - 1)]


def spread(times):
    """Spread of subproblem times (seconds, sorted or not)."""
    xs = sorted(times)
    if not xs:
        return {}
    total = sum(xs)
    med = statistics.median(xs)
    top = max(1, math.ceil(len(xs) / 100))
    return {"count": len(xs), "min_s": xs[0], "median_s": med, "p90_s": nearest_rank(xs, 90),
            "p99_s": nearest_rank(xs, 99), "max_s": xs[-1],
            "max_over_median": xs[-1] / med if med > 0 else None, "sum_s": total,
            "top1pct_count": top, "top1pct_share": sum(xs[-top:]) / total if total > 0 else None}


def configurations(a, mpi_ranks):
    """(name, kind, threads or ranks) in the order they are run."""
    c = [("plain T=1", "plain", 1, "")]
    for t in range(2, a.max_threads + 1):
        c += [("split %s T=%d" % (m, t), "split", t, m) for m in ("threads", "processes")]
        c += [("gecode T=%d" % t, "gecode", t, "gecode")]
    c += [("decomposed T=1", "decomposed", 1, "")]
    for t in range(2, a.max_threads + 1):
        c += [("decomposed %s T=%d" % (m, t), "decomposed", t, m) for m in ("threads", "processes")]
    c += [("mpi N=%d" % n, "mpi", n, "") for n in mpi_ranks]
    return c


def run_one(a, kind, k, mode, rep, tmp, mpirun):
    base = [a.hexcp, "search", a.boundary, "-H", str(a.H), "-V", str(a.V), "--json", "--quiet"]
    if a.cap > 0:
        base += ["--time-limit", str(a.cap)]
    work, env = None, None
    if kind == "plain":
        cmd = base + ["-t", "1"] + a.extra
    elif kind == "split":
        cmd = base + ["-t", str(k), "--split", str(a.split), "--parallel", mode] + a.extra
    elif kind == "gecode":
        cmd = base + ["-t", str(k), "--parallel", "gecode"] + a.extra
    elif kind == "decomposed":
        work = os.path.join(tmp, "decomposed-%sT%d-r%d" % (mode, k, rep))
        cmd = base + ["-t", str(k), "--split", str(a.split), "--work-dir", work] + \
              (["--parallel", mode] if mode else []) + a.extra
    else:
        work = os.path.join(tmp, "mpi-N%d-r%d" % (k, rep))
        cmd = [mpirun, "--oversubscribe", "-np", str(k)] + base + \
              ["--mpi", "--split", str(a.split), "--work-dir", work] + a.extra
        env = mpi_env()
    t0 = time.perf_counter()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, env=env,
                           timeout=(2 * a.cap + 120) if a.cap > 0 else None)
        rc, stdout, stderr = p.returncode, p.stdout, p.stderr
    except subprocess.TimeoutExpired as e:
        rc, stdout, stderr = "timeout", e.stdout or "", e.stderr or ""
        stdout = stdout.decode() if isinstance(stdout, bytes) else stdout
        stderr = stderr.decode() if isinstance(stderr, bytes) else stderr
    wall = time.perf_counter() - t0
    d = {}
    lines = stdout.strip().splitlines()
    if lines:
        try:
            d = json.loads(lines[-1])
        except ValueError:
            d = {}
    workers = k - 1 if kind == "mpi" else k
    row = {"repeat": rep, "config": "", "kind": kind, "mode": mode, "threads": k if kind != "mpi" else "",
           "mpi_ranks": k if kind == "mpi" else "", "workers": workers,
           "split": a.split if kind != "plain" else "", "rc": rc,
           "wall_s": round(wall, 6), "time_s": d.get("time_s"), "solutions": d.get("solutions"),
           "complete": d.get("complete"), "nodes": d.get("nodes"), "failures": d.get("failures"),
           "reported_threads": d.get("threads"), "reported_ranks": d.get("mpi_ranks"),
           "subproblems": d.get("subproblems"), "subproblems_done": d.get("subproblems_done"),
           "plan_s": None, "plan_nodes": None, "journal_records": None, "journal_nodes": None,
           "sub_min_s": None, "sub_median_s": None, "sub_p90_s": None, "sub_p99_s": None,
           "sub_max_s": None, "sub_max_over_median": None, "sub_sum_s": None,
           "sub_top1pct_share": None, "agree": None, "problems": "",
           "command": shlex.join(cmd)}
    problems = []
    if rc != 0:
        tail = " | ".join(stderr.strip().splitlines()[-3:])
        problems.append("exit status %s (%s)" % (rc, tail))
    if not d:
        problems.append("no JSON statistics on the last stdout line")
    if work:
        plan = read_plan_expansion(work)
        recs = read_journal(work)
        s = spread([t for (_, _, t) in recs])
        if plan:
            row["plan_s"], row["plan_nodes"] = plan["time_s"], plan["nodes"]
        row["journal_records"] = len(recs)
        row["journal_nodes"] = sum(n for (_, n, _) in recs)
        for key in ["min_s", "median_s", "p90_s", "p99_s", "max_s", "max_over_median", "sum_s",
                    "top1pct_share"]:
            row["sub_" + key] = s.get(key)
        if d:
            if len(recs) != d.get("subproblems_done") or len({i for (i, _, _) in recs}) != len(recs):
                problems.append("journal holds %d records (%d ids) for %s subproblems done" % (
                    len(recs), len({i for (i, _, _) in recs}), d.get("subproblems_done")))
            if d.get("subproblems_done") != d.get("subproblems"):
                problems.append("%s of %s subproblems done" % (d.get("subproblems_done"),
                                                             d.get("subproblems")))
            if plan is None:
                problems.append("no expansion line in the plan")
            elif plan["nodes"] + row["journal_nodes"] != d.get("nodes"):
                problems.append("expansion %d + journal %d nodes != %s reported" % (
                    plan["nodes"], row["journal_nodes"], d.get("nodes")))
        if not a.keep_work_dirs:
            shutil.rmtree(work, ignore_errors=True)
    if d and d.get("threads") != workers:
        problems.append("reports %s threads/workers, expected %d" % (d.get("threads"), workers))
    if d and kind == "mpi" and d.get("mpi_ranks") != k:
        problems.append("reports %s MPI ranks, expected %d" % (d.get("mpi_ranks"), k))
    return row, problems


def med(xs):
    xs = [x for x in xs if x is not None]
    return statistics.median(xs) if xs else None


def fmt(x, digits=3):
    if x is None:
        return ""
    if isinstance(x, int):
        return "{:,}".format(x)
    return ("%%.%dg" % digits) % x


def markdown(a, meta, summary, base):
    inst = "%s H ≤ %d, V ≤ %d" % (os.path.basename(a.boundary), a.H, a.V)
    out = ["## %s, commit %s: parallel and distributed search, %s" % (meta["date"][:10],
                                                                       meta["commit"], inst), ""]
    out.append("Command: `%s`; machine: `nproc` = %d, CPU \"%s\"; %s; K = %d subproblems per "
               "worker; %d repeat%s, interleaved, median shown; wall time measured by the script "
               "(with process and mpirun start-up), search time as hexcp reports it." % (
                   meta["command"], meta["nproc"], meta["cpu"], meta["hexcp_version"].replace(
                       "\n", ", "), a.split, a.repeats, "" if a.repeats == 1 else "s"))
    out.append("")
    if base:
        out.append("Baseline (plain DFS, 1 thread): %s solutions, %s nodes, %s s wall, %s s search."
                   % (fmt(base["solutions"]), fmt(base["nodes"]), fmt(base["wall_s"]),
                      fmt(base["time_s"])))
        out.append("")
    out.append("| search | workers | subproblems | wall (s) | search (s) | speed-up | efficiency "
               "| speed-up (search time) | wall against | agree |")
    out.append("|---|---|---|---|---|---|---|---|---|---|")
    for s in summary:
        out.append("| %s | %d | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            s["config"], s["workers"], fmt(s["subproblems"]), fmt(s["wall_s"]), fmt(s["time_s"]),
            fmt(s["speedup"]), fmt(s["efficiency"], 2), fmt(s["speedup_search"]),
            s.get("vs", ""), "yes" if s["agree"] else "**NO**"))
    rows = [s for s in summary if s.get("sub_count")]
    if rows:
        out.append("")
        out.append("Subproblem times from the journals (ms; median over repeats of each figure; "
                   "top 1 % = the share of the summed subproblem time taken by the largest "
                   "ceil(count/100) subproblems); plan = the breadth-first expansion:")
        out.append("")
        out.append("| search | plan (ms) | subproblems | min | median | p90 | p99 | max | max/median "
                   "| top 1 % share | sum (s) |")
        out.append("|---|---|---|---|---|---|---|---|---|---|---|")
        ms = lambda x: fmt(None if x is None else 1000 * x)
        for s in rows:
            out.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                s["config"], ms(s["plan_s"]), fmt(s["sub_count"]), ms(s["sub_min_s"]),
                ms(s["sub_median_s"]), ms(s["sub_p90_s"]), ms(s["sub_p99_s"]), ms(s["sub_max_s"]),
                fmt(s["sub_max_over_median"]),
                "" if s["sub_top1pct_share"] is None else "%.1f %%" % (100 * s["sub_top1pct_share"]),
                fmt(s["sub_sum_s"])))
    return "\n".join(out)


def main():
    argv = sys.argv[1:]
    extra = argv[argv.index("--") + 1:] if "--" in argv else []
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("hexcp")
    ap.add_argument("boundary", nargs="?", default=os.path.join(DATA, "pyramid.mesh"))
    ap.add_argument("-H", type=int, default=200, help="--max-hexes (default 200)")
    ap.add_argument("-V", type=int, default=11, help="--max-interior-vertices (default 11)")
    ap.add_argument("--split", type=int, default=64, help="K: subproblems per worker (default 64)")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--max-threads", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--mpi-ranks", default="",
                    help="comma-separated mpirun -np values (default 2..max-threads+1), or none")
    ap.add_argument("--cap", type=float, default=0,
                    help="--time-limit of every run in seconds (0 = none); a capped run disagrees")
    ap.add_argument("--csv", default="", help="default bench/results/parallel-...csv; - = none")
    ap.add_argument("--json", default="", help="default bench/results/parallel-...json; - = none")
    ap.add_argument("--keep-work-dirs", action="store_true",
                    help="keep the work directories (their path is printed)")
    ap.add_argument("--only", default="",
                    help="comma-separated kinds to run (plain, split, gecode, decomposed, mpi); "
                         "default all (plain, the baseline, always runs)")
    ap.add_argument("--smoke", action="store_true")
    a = ap.parse_args(argv[:argv.index("--")] if "--" in argv else argv)
    a.extra = extra
    if a.smoke:
        a.boundary = os.path.join(DATA, "block_3x1x1.mesh")
        a.H, a.V, a.repeats, a.max_threads = 12, 6, 1, min(a.max_threads, 2)
        a.mpi_ranks = a.mpi_ranks or "3"
        a.csv, a.json = a.csv or "-", a.json or "-"
    a.hexcp = os.path.abspath(a.hexcp) if os.sep in a.hexcp else (shutil.which(a.hexcp) or a.hexcp)
    a.boundary = os.path.abspath(a.boundary)  # the MPI ranks run in other directories
    if a.repeats < 1 or a.max_threads < 1 or a.split < 1:
        ap.error("--repeats, --max-threads and --split must be at least 1")
    inst = os.path.splitext(os.path.basename(a.boundary))[0]
    stem = os.path.join(RESULTS, "parallel-%s-H%d-V%d" % (inst, a.H, a.V))
    csv_path = None if a.csv == "-" else (a.csv or stem + ".csv")
    json_path = None if a.json == "-" else (a.json or stem + ".json")

    meta = machine(a.hexcp)
    meta["command"] = shlex.join(["bench/parallel.py"] + sys.argv[1:])
    notes = []
    if a.mpi_ranks.strip().lower() == "none":
        ranks = []
        notes.append("MPI runs not asked for (--mpi-ranks none)")
    else:
        ranks = [int(x) for x in a.mpi_ranks.split(",") if x.strip()] if a.mpi_ranks else \
                list(range(2, a.max_threads + 2))
        if any(n < 2 for n in ranks):
            ap.error("--mpi-ranks: every N must be at least 2 (rank 0 solves nothing)")
    mpirun = shutil.which("mpirun")
    tmp = tempfile.mkdtemp(prefix="hexcp-parallel-")
    if ranks and not mpirun:
        notes.append("MPI runs skipped: no mpirun on PATH")
        ranks = []
    elif ranks and MPI_OFF in meta["hexcp_version"]:
        notes.append("MPI runs skipped: `hexcp --version` says \"%s\"" % MPI_OFF)
        ranks = []
    for n in notes:
        print("NOTE: " + n, flush=True)

    configs = configurations(a, ranks)
    if a.only:
        kinds = {k.strip() for k in a.only.split(",")} | {"plain"}
        configs = [c for c in configs if c[1] in kinds]
    runs, bad, ref = [], [], None
    for rep in range(1, a.repeats + 1):
        for (name, kind, k, mode) in configs:
            row, problems = run_one(a, kind, k, mode, rep, tmp, mpirun)
            row["config"] = name
            # The reference is the first complete plain run (configurations() puts plain first);
            # later plain runs are checked against it like the others.
            if ref is None and kind == "plain" and row["complete"] and not problems:
                ref = row
            if ref is None:
                problems.append("no complete baseline run to compare with")
            else:
                if not row["complete"]:
                    problems.append("not complete")
                for key in ["solutions", "nodes"]:
                    if row[key] != ref[key]:
                        problems.append("%s %s, baseline %s" % (key, row[key], ref[key]))
            row["agree"] = not problems
            row["problems"] = "; ".join(problems)
            if problems:
                bad.append("%s (repeat %d): %s" % (name, rep, row["problems"]))
            runs.append((row, problems))
            print("r%d %-16s %8.3f s wall %8s s search %10s nodes %6s solutions %-9s%s" % (
                rep, name, row["wall_s"], fmt(row["time_s"]), row["nodes"], row["solutions"],
                "complete" if row["complete"] else "STOPPED",
                ("  DISAGREE: " + row["problems"]) if problems else ""), flush=True)

    summary = []
    for (name, kind, k, mode) in configs:
        rs = [r for (r, _) in runs if r["config"] == name]
        s = {"config": name, "kind": kind, "mode": mode, "workers": rs[0]["workers"],
             "threads": rs[0]["threads"], "mpi_ranks": rs[0]["mpi_ranks"],
             "repeats": len(rs), "agree": all(r["agree"] for r in rs),
             "solutions": rs[0]["solutions"], "nodes": rs[0]["nodes"],
             "subproblems": med([r["subproblems"] for r in rs]) if kind != "plain" else None,
             "wall_s": med([r["wall_s"] for r in rs]), "time_s": med([r["time_s"] for r in rs]),
             "wall_s_all": [r["wall_s"] for r in rs], "time_s_all": [r["time_s"] for r in rs]}
        for key in ["plan_s", "sub_min_s", "sub_median_s", "sub_p90_s", "sub_p99_s", "sub_max_s",
                    "sub_max_over_median", "sub_sum_s", "sub_top1pct_share"]:
            s[key] = med([r[key] for r in rs])
        s["sub_count"] = med([r["journal_records"] for r in rs])
        if isinstance(s["sub_count"], float) and s["sub_count"].is_integer():
            s["sub_count"] = int(s["sub_count"])
        if isinstance(s["subproblems"], float) and s["subproblems"].is_integer():
            s["subproblems"] = int(s["subproblems"])
        summary.append(s)
    plain = summary[0]
    for s in summary:
        s["speedup"] = plain["wall_s"] / s["wall_s"] if plain["wall_s"] and s["wall_s"] else None
        s["speedup_search"] = (plain["time_s"] / s["time_s"]
                               if plain["time_s"] and s["time_s"] else None)
        s["efficiency"] = s["speedup"] / s["workers"] if s["speedup"] else None
    # Overheads: decomposed against plain/split at the same T; Gecode's work stealing against the
    # split in processes (the default) at the same T; MPI against decomposed at T = N-1.
    by = {(s["kind"], s["workers"], s["mode"]): s for s in summary}
    for s in summary:
        other = None
        if s["kind"] == "decomposed":
            other = by.get(("plain", 1, "")) if s["workers"] == 1 else \
                by.get(("split", s["workers"], s["mode"]))
        elif s["kind"] == "split":
            other = by.get(("split", s["workers"], "threads")) if s["mode"] == "processes" else None
        elif s["kind"] == "gecode":
            other = by.get(("split", s["workers"], "processes"))  # the default engine
        elif s["kind"] == "mpi":
            other = by.get(("decomposed", s["workers"], "processes")) or \
                by.get(("decomposed", s["workers"], ""))
        if other and other["wall_s"] and s["wall_s"]:
            s["vs_config"], s["vs_ratio"] = other["config"], s["wall_s"] / other["wall_s"]
            s["vs"] = "%.2f × %s" % (s["vs_ratio"], other["config"])

    base = {"solutions": plain["solutions"], "nodes": plain["nodes"], "wall_s": plain["wall_s"],
            "time_s": plain["time_s"]}
    md = markdown(a, meta, summary, base)
    fields = list(runs[0][0].keys())
    if csv_path:
        os.makedirs(os.path.dirname(os.path.abspath(csv_path)), exist_ok=True)
        with open(csv_path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=fields)
            w.writeheader()
            w.writerows(r for (r, _) in runs)
    if json_path:
        os.makedirs(os.path.dirname(os.path.abspath(json_path)), exist_ok=True)
        doc = {"machine": meta, "instance": {"boundary": os.path.relpath(a.boundary, ROOT)
                                             if a.boundary.startswith(ROOT) else a.boundary,
                                             "max_hexes": a.H, "max_interior_vertices": a.V,
                                             "extra": a.extra},
               "split": a.split, "repeats": a.repeats, "max_threads": a.max_threads,
               "mpi_ranks": ranks, "notes": notes,
               "baseline": base, "summary": summary, "runs": [r for (r, _) in runs],
               "disagreements": bad, "markdown": md}
        with open(json_path, "w") as f:
            json.dump(doc, f, indent=1)
    print()
    print(md)
    print()
    for n in notes:
        print("NOTE: " + n)
    if csv_path or json_path:
        print("wrote " + ", ".join(p for p in [csv_path, json_path] if p))
    if a.keep_work_dirs:
        print("work directories kept in " + tmp)
    else:
        shutil.rmtree(tmp, ignore_errors=True)
    if bad:
        print()
        for b in bad:
            print("DISAGREE: " + b)
        print("parallel benchmark: %d run%s DISAGREE with the baseline or failed a check" % (
            len(bad), "" if len(bad) == 1 else "s"))
        sys.exit(1)
    print("parallel benchmark: all runs agree (%d runs, %d configurations)" % (len(runs),
                                                                               len(configs)))


if __name__ == "__main__":
    main()
