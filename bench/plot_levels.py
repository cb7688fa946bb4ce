#!/usr/bin/env python3
"""Plot nodes and time against the level, log scale, one curve per CSV (thesis Figure 27).

  bench/plot_levels.py OUT.svg LABEL=FILE.csv [LABEL=FILE.csv ...]

Each CSV comes from bench/search_levels.py; only complete single-thread rows are drawn. Needs
gnuplot (Debian: gnuplot-nox); writes SVG.
"""
import csv, os, subprocess, sys, tempfile

def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out = sys.argv[1]
    series = [a.split("=", 1) for a in sys.argv[2:]]
    tmp = tempfile.mkdtemp()
    plots_nodes, plots_time = [], []
    for k, (label, path) in enumerate(series):
        rows = [r for r in csv.DictReader(open(path))
                if r["threads"] == "1" and r["complete"] == "True"]
        dat = os.path.join(tmp, "s%d.dat" % k)
        with open(dat, "w") as f:
            for r in rows:
                f.write("%s %s %s\n" % (r["level"], r["nodes"], max(float(r["time_s"]), 1e-4)))
        by = rows[0]["by"] if rows else "level"
        plots_nodes.append("'%s' using 1:2 with linespoints title '%s'" % (dat, label))
        plots_time.append("'%s' using 1:3 with linespoints title '%s'" % (dat, label))
    xlabel = "interior vertices" if by == "interior" else "hexahedra"
    script = """set terminal svg size 1000,420 dynamic
set output '%s'
set multiplot layout 1,2
set logscale y
set grid
set key top left
set xlabel 'at most ... %s'
set ylabel 'nodes'
plot %s
set ylabel 'time (s)'
plot %s
unset multiplot
""" % (out, xlabel, ", ".join(plots_nodes), ", ".join(plots_time))
    gp = os.path.join(tmp, "plot.gp")
    open(gp, "w").write(script)
    subprocess.run(["gnuplot", gp], check=True)

if __name__ == "__main__":
    main()
