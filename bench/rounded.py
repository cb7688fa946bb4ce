#!/usr/bin/env python3
"""A bundled block's boundary rounded: its vertices pushed towards the
circumscribed sphere (by ALPHA) and jittered (uniform in +-JITTER, seeded), so
that no two of its quads are coplanar. The quads are unchanged.

    python3 bench/rounded.py IN.mesh OUT.mesh [--alpha 0.3] [--jitter 0.04] [--seed 1]
"""
import argparse
import math
import random


def rounded(src, dst, seed=1, alpha=0.3, jitter=0.04):
    rng = random.Random(seed)
    lines = open(src).read().split("\n")
    i = next(k for k, l in enumerate(lines) if l.strip().lower() == "vertices")
    n = int(lines[i + 1])
    pts = [[float(x) for x in lines[i + 2 + k].split()[:3]] for k in range(n)]
    c = [sum(p[d] for p in pts) / n for d in range(3)]
    r_max = max(math.dist(p, c) for p in pts)
    for k, p in enumerate(pts):
        r = math.dist(p, c)
        s = (1 - alpha) + alpha * r_max / r if r > 0 else 1
        q = [c[d] + (p[d] - c[d]) * s + rng.uniform(-jitter, jitter) for d in range(3)]
        lines[i + 2 + k] = "%r %r %r 0" % tuple(q)
    open(dst, "w").write("\n".join(lines))


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("src")
    ap.add_argument("dst")
    ap.add_argument("--alpha", type=float, default=0.3)
    ap.add_argument("--jitter", type=float, default=0.04)
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    rounded(a.src, a.dst, a.seed, a.alpha, a.jitter)
