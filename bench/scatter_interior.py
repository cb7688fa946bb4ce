#!/usr/bin/env python3
"""A tangled start for `hexcp untangle --start file`: the mesh's vertices from
index NB on (the interior ones; 0-based) moved to random points of the unit
box (seeded), everything else unchanged.

    python3 bench/scatter_interior.py IN.mesh OUT.mesh NB [--seed 3]
"""
import argparse
import random

ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
ap.add_argument("src")
ap.add_argument("dst")
ap.add_argument("nb", type=int, help="number of boundary vertices (kept)")
ap.add_argument("--seed", type=int, default=3)
a = ap.parse_args()
lines = open(a.src).read().split("\n")
i = lines.index("Vertices")
n = int(lines[i + 1])
random.seed(a.seed)
for k in range(a.nb, n):
    lines[i + 2 + k] = "%r %r %r 0" % (random.random(), random.random(), random.random())
open(a.dst, "w").write("\n".join(lines))
