"""Design search for the point block (docs/theorem4.md, Sec. 2): a 2x2 block of boxes
of side l (block side 1 here), boundary vertices at multiples of 1/6 (the b sides of
the twelve boxes around it), one interior vertex carrying the input point.

The point may be anywhere within 1/4 (+ margin) of the block centre per axis.  That
square is covered by *cells*; each cell gets its own variant: interior points and a
triangulation in which the point vertex may move anywhere in the cell (checked at the
cell's corners: convexity, docs/acute-tiles.md), with every other vertex fixed.  By
the 8 symmetries of the block only cells with centre 0 <= cy <= cx are designed.

Per cell: seeds glued from the stored bbbb tile and the point tile (one per quadrant,
the vertex nearest the cell centre moved there), then (1) minimise the worst aspect
ratio with the point fixed at the cell centre, (2) maximise the half-side of the square
the point may move in (caps 1.655 incident at the corners, 1.64 others), all SLSQP on a
fixed triangulation.  A cell whose best half-side is below its own is split in four.
Design tool (numpy, scipy; /usr/bin/python3); the result is snapped to 1/DEN and
checked exactly by point_block.py.

  /usr/bin/python3 tools/tilegen/point_block_search.py [--jobs 2] [--seconds 40]
writes tools/tilegen/point_block_raw.json (floats, not kept in git); then
  python3 tools/tilegen/point_block.py --snap --write   snaps, checks exactly, stores
  tools/tilegen/point_block.json and regenerates src/construct/theorem4_block.c.
"""
import argparse
import json
import math
import os
import sys
import time
from fractions import Fraction as F
from multiprocessing import Pool

import numpy as np
from scipy.optimize import minimize

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import tilecommon as tc  # noqa: E402
import point_block as pb  # noqa: E402

CAP_INC, CAP_OTHER = 1.655, 1.64
B = [(float(x), float(y)) for x, y in pb.block_boundary()]
NB = len(B)


def aspect(a, b, c):
    ar = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    if ar <= 1e-15:
        return math.inf
    l2 = max((b[0] - a[0]) ** 2 + (b[1] - a[1]) ** 2, (c[0] - b[0]) ** 2 + (c[1] - b[1]) ** 2,
             (a[0] - c[0]) ** 2 + (a[1] - c[1]) ** 2)
    return l2 / ar


def glued_seed(point_quadrant):
    """Four quarter tiles (bbbb, or the point tile in quadrant point_quadrant) glued:
    returns (interior points, triangles, index of the point tile's centre or -1)."""
    d = json.load(open(os.path.join(HERE, "acute_tiles.json")))
    bp, _ = tc.boundary("bbbb")
    tiles = {}
    for name, t in (("bbbb", d["tiles"]["bbbb"]), ("point", d["point_tile"])):
        loc = [(float(x), float(y)) for x, y in bp] + [(float(F(x)), float(F(y))) for x, y in t["interior"]]
        tiles[name] = (loc, [tuple(x) for x in t["tris"]])
    allp = list(B)
    idx = {(round(x * 1440), round(y * 1440)): i for i, (x, y) in enumerate(B)}
    tris, centre = [], -1
    for q, (ox, oy) in enumerate(((0, 0), (.5, 0), (0, .5), (.5, .5))):
        name = "point" if q == point_quadrant else "bbbb"
        loc, tt = tiles[name]
        m = []
        for j, (x, y) in enumerate(loc):
            p = (ox + x / 2, oy + y / 2)
            key = (round(p[0] * 1440), round(p[1] * 1440))
            if key not in idx:
                idx[key] = len(allp)
                allp.append(p)
            m.append(idx[key])
            if name == "point" and j == d["point_tile"]["vertex"]:
                centre = idx[key]
        tris += [(m[a], m[b], m[c]) for a, b, c in tt]
    return allp[NB:], tris, centre


def _coords(base, free, z):
    P = base.copy()
    for n, j in enumerate(free):
        P[NB + j] = z[2 * n:2 * n + 2]
    return P


def _tri_terms(P, T, t):
    A, Bq, C = P[T[:, 0]], P[T[:, 1]], P[T[:, 2]]
    ar = (Bq[:, 0] - A[:, 0]) * (C[:, 1] - A[:, 1]) - (Bq[:, 1] - A[:, 1]) * (C[:, 0] - A[:, 0])
    e = [((Bq - A) ** 2).sum(1), ((C - Bq) ** 2).sum(1), ((A - C) ** 2).sum(1)]
    return np.concatenate([t * ar - x for x in e])


def minmax(inter, tris, v):
    """Move every interior point but v to minimise the worst aspect ratio."""
    base = np.array(B + inter, dtype=float)
    T = np.array(tris)
    free = [j for j in range(len(inter)) if NB + j != v]
    t0 = min(max(aspect(*[tuple(base[i]) for i in tt]) for tt in tris), 50.0)
    z0 = np.concatenate([base[NB + j] for j in free] + [[t0 * 1.01]])
    res = minimize(lambda z: z[-1], z0, jac=lambda z: np.eye(len(z))[-1],
                   constraints=[{"type": "ineq", "fun": lambda z: 100 * _tri_terms(_coords(base, free, z), T, z[-1])}],
                   method="SLSQP", options={"maxiter": 300, "ftol": 1e-12})
    P = _coords(base, free, res.x)
    ni = [tuple(p) for p in P[NB:]]
    allp = B + ni
    return ni, max(aspect(*[allp[i] for i in tt]) for tt in tris)


def maxdelta(inter, tris, v):
    """Move every interior point but v to maximise the half-side of v's square."""
    base = np.array(B + inter, dtype=float)
    T = np.array(tris)
    inc = np.array([v in t for t in tris])
    free = [j for j in range(len(inter)) if NB + j != v]

    def cons(z):
        P = _coords(base, free, z)
        out = [_tri_terms(P, T[~inc], CAP_OTHER)]
        for sx in (-1, 1):
            for sy in (-1, 1):
                Q = P.copy()
                Q[v] = P[v] + np.array([sx * z[-1], sy * z[-1]])
                out.append(_tri_terms(Q, T[inc], CAP_INC))
        return 100 * np.concatenate(out)

    z0 = np.concatenate([base[NB + j] for j in free] + [[0.0]])
    res = minimize(lambda z: -z[-1], z0, jac=lambda z: -np.eye(len(z))[-1],
                   constraints=[{"type": "ineq", "fun": cons}], method="SLSQP",
                   options={"maxiter": 400, "ftol": 1e-12})
    P = _coords(base, free, res.x)
    return [tuple(p) for p in P[NB:]], float(res.x[-1]), bool(min(cons(res.x)) > -1e-7)


def design_cell(args):
    cx, cy, r, seconds = args
    P = (0.5 + cx, 0.5 + cy)
    t0 = time.time()
    best = None
    seeds = []
    for q in (-1, 0, 1, 2, 3):
        inter, tris, centre = glued_seed(q)
        # vertices to move to P: the point tile's centre, and the nearest ones
        order = sorted(range(len(inter)), key=lambda j: math.hypot(inter[j][0] - P[0], inter[j][1] - P[1]))
        cand = ([centre - NB] if centre >= 0 else []) + order[:2]
        for j in cand:
            seeds.append((math.hypot(inter[j][0] - P[0], inter[j][1] - P[1]), q, j, inter, tris))
    seeds.sort(key=lambda s: s[0])
    for dist, q, j, inter, tris in seeds:
        if time.time() - t0 > seconds:
            break
        inter = list(inter)
        inter[j] = P
        v = NB + j
        try:
            ni, worst = minmax(inter, tris, v)
            if worst > 1.64:
                continue
            ni, delta, ok = maxdelta(ni, tris, v)
        except Exception:
            continue
        if ok and (best is None or delta > best["delta"]):
            ni = list(ni)
            ni[j] = P
            best = {"delta": delta, "interior": ni, "tris": tris, "vertex": v}
            if delta >= r + 0.002:
                break
    return (cx, cy, r, best)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--seconds", type=float, default=40)
    ap.add_argument("--depth", type=int, default=2)
    a = ap.parse_args()
    S = pb.CELL_SPACING  # Fraction
    cells = []
    n = int(pb.COVER / S) + 1
    for i in range(n + 1):
        for j in range(i + 1):
            if (i - F(1, 2)) * S <= pb.COVER:
                cells.append((i * S, j * S, S / 2 + pb.CELL_OVERLAP))
    done = []
    with Pool(a.jobs) as pool:
        for depth in range(a.depth + 1):
            todo = [(float(cx), float(cy), float(r), a.seconds) for cx, cy, r in cells]
            exact = {(float(cx), float(cy)): (cx, cy, r) for cx, cy, r in cells}
            cells = []
            for cx, cy, r, best in pool.imap_unordered(design_cell, todo):
                ex = exact[(cx, cy)]
                got = best["delta"] if best else None
                print("cell (%.4f, %.4f) r %.4f: delta %s" % (cx, cy, r, got), flush=True)
                if best and best["delta"] >= r + 0.001:
                    done.append({"c": [str(ex[0]), str(ex[1])], "r": str(ex[2]), "float_delta": best["delta"],
                                 "vertex": best["vertex"], "interior": best["interior"], "tris": best["tris"]})
                elif depth < a.depth:
                    h = (ex[2] - pb.CELL_OVERLAP) / 2
                    for sx in (-1, 1):
                        for sy in (-1, 1):
                            ncx, ncy = ex[0] + sx * h, ex[1] + sy * h
                            if ncy <= ncx + h and ncx >= -h and ncy >= -h:  # touches 0 <= y <= x
                                cells.append((ncx, ncy, h + pb.CELL_OVERLAP))
                else:
                    print("  FAILED", flush=True)
    json.dump({"cells_float": done}, open(os.path.join(HERE, "point_block_raw.json"), "w"), indent=0)
    print("%d variants" % len(done))


if __name__ == "__main__":
    main()
