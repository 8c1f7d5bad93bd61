#!/usr/bin/env python3
"""Table of Lemma 3 gadgets for points that are not central (Theorem 2, coarse kind).

The Lemma 3 gadget (src/construct/theorem2_gadget.c) accepts x (relative to the grid
corner y, surrounding boxes of side 1) in [1/4,1/2]^2 only.  Its triangulation stays
good for other x when its three interior points 9, 10, 11 move.  This program splits
the quadrant [0,1/2]^2 into N x N closed subcells (N = 16: side 1/32) and, per subcell,
searches (Nelder-Mead from a few starts, numerically) for interior points that keep
every triangle at aspect <= 2 for every x of the subcell, snaps them to multiples of
1/256, and verifies the snapped gadget EXACTLY (fractions) at the subcell's 4 corners.

Why the corners suffice: with 9, 10, 11 fixed, for each triangle the set of good x
(counterclockwise and longest^2 <= 2 * orient, i.e. aspect <= 2 in the paper's
definition) is an intersection of half-planes (the side without x, and orient > 0)
and disks (|x - p|^2 <= 2 orient(x, p, q) has Hessian 2I), so it is convex and contains
the subcell iff it contains its corners.  Aspect <= 2 implies no angle above 90 degrees.
All 14 triangles counterclockwise with the fixed boundary of G and the same
combinatorics as the Lemma 3 gadget: a valid triangulation of G (docs/nonobtuse.md).

Output: src/construct/theorem2_table.inc (a C table; 0 = no gadget for the subcell).
tests/test_nonobtuse_table.c re-checks every entry exactly in integers.
Run:  /usr/bin/python3 tools/tilegen/nonobtuse_table.py [--n 16] [--out PATH]
Needs numpy and scipy (search only; the exact check is standard library).
"""
import argparse
from fractions import Fraction as F

BOUND = [(-1, -1), (0, -1), (1, -1), (1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0)]
TRIS = [(8, 3, 4), (8, 4, 5), (8, 5, 9), (8, 11, 3), (8, 9, 10), (8, 10, 11), (9, 5, 6), (9, 6, 7),
        (9, 7, 10), (10, 7, 0), (10, 0, 1), (10, 1, 11), (11, 1, 2), (11, 2, 3)]
LEMMA3 = [-0.5, 0.5, -0.25, -0.25, 0.5, -0.5]
DEN = 256


def worst(params, corners):
    """Largest aspect ratio (longest^2 / orient) over the corners; orient <= 0 is huge."""
    P = list(BOUND) + [None, tuple(params[0:2]), tuple(params[2:4]), tuple(params[4:6])]
    w = 0.0
    for c in corners:
        P[8] = c
        for a, b, d in TRIS:
            p, q, r = P[a], P[b], P[d]
            o = (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
            if o <= 0:
                return 1e3 - o
            L = max((q[0] - p[0]) ** 2 + (q[1] - p[1]) ** 2, (r[0] - q[0]) ** 2 + (r[1] - q[1]) ** 2,
                    (p[0] - r[0]) ** 2 + (p[1] - r[1]) ** 2)
            w = max(w, L / o)
    return w


def exact_ok(steiner, corners):
    """steiner: 6 Fractions; corners: Fractions. Exact: every triangle ccw, aspect <= 2."""
    P = [(F(a), F(b)) for a, b in BOUND] + [None, (steiner[0], steiner[1]), (steiner[2], steiner[3]),
                                             (steiner[4], steiner[5])]
    for c in corners:
        P[8] = c
        area = 0
        for a, b, d in TRIS:
            p, q, r = P[a], P[b], P[d]
            o = (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
            if o <= 0:
                return False
            area += o
            for u, v in ((p, q), (q, r), (r, p)):
                if (u[0] - v[0]) ** 2 + (u[1] - v[1]) ** 2 > 2 * o:
                    return False
        if area != 8:  # twice the area of G = [-1,1]^2
            return False
    return True


def search(n):
    import numpy as np
    from scipy.optimize import minimize
    rng = np.random.default_rng(1)
    table = {}
    good = [np.array(LEMMA3)]
    for i in range(n):
        for j in range(i, n):  # the gadget is symmetric about the diagonal: mirror j < i
            lo = (F(i, 2 * n), F(j, 2 * n))
            hi = (F(i + 1, 2 * n), F(j + 1, 2 * n))
            cf = [(a, b) for a in (lo[0], hi[0]) for b in (lo[1], hi[1])]
            cd = [(float(a), float(b)) for a, b in cf]
            found = None
            starts = [np.array(LEMMA3)] + good[-6:] + [np.array(LEMMA3) + rng.normal(0, 0.1, 6) for _ in range(8)]
            for s in starts:
                r = minimize(lambda p: worst(p, cd), s, method='Nelder-Mead',
                             options={'maxiter': 2500, 'xatol': 1e-9, 'fatol': 1e-12})
                cand = [F(round(v * DEN), DEN) for v in r.x]
                if r.fun <= 2.0 and exact_ok(cand, cf):
                    found = cand
                    good.append(r.x)
                    if r.fun < 1.98:
                        break
            table[(i, j)] = found
            if found is not None:  # mirror about the diagonal: 9 <-> 11, 10 reflected
                m = [found[5], found[4], found[3], found[2], found[1], found[0]]
                cfm = [(b, a) for a, b in cf]
                assert exact_ok(m, cfm)
                table[(j, i)] = m
            elif (j, i) not in table:
                table[(j, i)] = None
            print(i, j, 'ok' if found else '--', flush=True)
    return table


def emit(table, n, out):
    with open(out, 'w') as f:
        f.write('/* Generated by tools/tilegen/nonobtuse_table.py: per closed subcell\n'
                ' * [i/%d, (i+1)/%d] x [j/%d, (j+1)/%d] of x - y (quadrant 0, surrounding box side 1),\n'
                ' * the interior points 9, 10, 11 of the gadget in units of 1/%d, or all zero when\n'
                ' * the subcell has none. Checked exactly at the corners (see the program). */\n'
                % (2 * n, 2 * n, 2 * n, 2 * n, DEN))
        f.write('#define QTM_NOB_TABLE_N %d\n#define QTM_NOB_TABLE_DEN %d\n' % (n, DEN))
        f.write('static const signed short qtm_nob_table[QTM_NOB_TABLE_N][QTM_NOB_TABLE_N][6] = {\n')
        for i in range(n):
            f.write('    {\n')
            for j in range(n):
                e = table[(i, j)]
                v = [int(x * DEN) for x in e] if e else [0] * 6
                f.write('        {%s},\n' % ', '.join('%d' % x for x in v))
            f.write('    },\n')
        f.write('};\n')


if __name__ == '__main__':
    ap = argparse.ArgumentParser()
    ap.add_argument('--n', type=int, default=16)
    ap.add_argument('--out', default='src/construct/theorem2_table.inc')
    a = ap.parse_args()
    t = search(a.n)
    emit(t, a.n, a.out)
    print('covered', sum(1 for v in t.values() if v), 'of', a.n * a.n)
