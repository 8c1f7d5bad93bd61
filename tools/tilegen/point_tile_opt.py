"""Re-optimise a tile so that one interior vertex (the one that will carry an input
point) can move in as large a square as possible (half-side delta), keeping every
incident triangle at aspect <= 5/3 at the square's corners (sufficient by convexity,
see docs/acute-tiles.md) and every other triangle below a cap.  Fixed triangulation;
scipy SLSQP.  Design tool (numpy/scipy); the result is snapped and checked exactly by
acute_tiles.py like any other tile.

  /usr/bin/python3 tools/tilegen/point_tile_opt.py aaaa VERTEX [CAP_INCIDENT] [CAP_OTHER]
prints the optimised interior points; acute_tiles.py --point-opt does the whole cycle.
"""
import math
import sys

import numpy as np
from scipy.optimize import minimize

import tilecommon as tc


def optimise(labels, interior, tris, v, cap_inc=1.655, cap_other=1.64, fix_v=True):
    bpts, _ = tc.boundary(labels)
    nb = len(bpts)
    base = np.array([(float(x), float(y)) for x, y in bpts] +
                    [(float(x), float(y)) for x, y in interior])
    k = len(interior)
    T = np.array(tris)
    inc = np.array([v in t for t in tris])
    free = [j for j in range(k) if not (fix_v and nb + j == v)]

    def coords(z):
        P = base.copy()
        for n, j in enumerate(free):
            P[nb + j] = z[2 * n:2 * n + 2]
        return P

    def tri_cons(P, mask, cap):
        A, B, C = P[T[mask, 0]], P[T[mask, 1]], P[T[mask, 2]]
        ar = (B[:, 0] - A[:, 0]) * (C[:, 1] - A[:, 1]) - (B[:, 1] - A[:, 1]) * (C[:, 0] - A[:, 0])
        e = [((B - A) ** 2).sum(1), ((C - B) ** 2).sum(1), ((A - C) ** 2).sum(1)]
        return np.concatenate([cap * ar - x for x in e])

    def cons(z):
        P = coords(z)
        d = z[-1]
        out = [tri_cons(P, ~inc, cap_other)]
        for sx in (-1, 1):
            for sy in (-1, 1):
                Q = P.copy()
                Q[v] = P[v] + np.array([sx * d, sy * d])
                out.append(tri_cons(Q, inc, cap_inc))
        return np.concatenate(out)

    z0 = np.concatenate([base[nb + j] for j in free] + [[0.0]])
    res = minimize(lambda z: -z[-1], z0, jac=lambda z: -np.eye(len(z))[-1],
                   constraints=[{"type": "ineq", "fun": cons}], method="SLSQP",
                   options={"maxiter": 500, "ftol": 1e-12})
    P = coords(res.x)
    return [tuple(p) for p in P[nb:]], float(res.x[-1]), bool(min(cons(res.x)) > -1e-9)


if __name__ == "__main__":
    import json
    import os
    here = os.path.dirname(os.path.abspath(__file__))
    d = json.load(open(os.path.join(here, "acute_tiles.json")))
    p = sys.argv[1]
    v = int(sys.argv[2])
    from fractions import Fraction as F
    t = d["tiles"][p]
    inter = [(F(x), F(y)) for x, y in t["interior"]]
    caps = [float(x) for x in sys.argv[3:5]] or [1.655, 1.64]
    pts, delta, ok = optimise(p, inter, [tuple(x) for x in t["tris"]], v, *caps)
    print("delta %.6f feasible %s" % (delta, ok))
    print(json.dumps(pts))
