#!/usr/bin/env python3
"""Verification of the Lemma 3 gadget (Theorem 2, nonobtuse): the construction of
src/construct/theorem2_gadget.c, re-implemented here independently from the paper's text.

Units: y (the quadtree corner) at the origin, surrounding boxes of side 1, the 2l
square G = [-1,1]^2.  x in quadrant 0, accepted region R = [1/4,1/2]^2 (the other
quadrants are rotations, which change neither angles nor aspect ratios).

Checks
  1. EXACT (fractions): for each of the 14 triangles, the set of x with
     longest^2 <= 2 * (2*signed area) is convex (the constraint of the side not
     touching x is a half-plane, each side touching x gives a disk, because
     |x-p|^2 - 2*orient(x,p,q) is a quadratic with Hessian 2I); so aspect <= 2 on all of
     R iff it holds at R's 4 corners, which is tested exactly.  Aspect <= 2 implies
     max angle <= 90 (a triangle with max angle g has aspect >= 2 tan(g/2)), and the
     positive orientation is part of the test, so every x in R gives a valid,
     nonobtuse triangulation with aspect <= 2.  Also exact: the area sum is 4 and the
     triangulation is conforming (checked at the corners and at a rational grid).
  2. NUMERIC: a fine grid over R (default 401 x 401), plus 4001 samples along each
     edge of R, records the worst aspect ratio and max angle per triangle class.
  3. Extent: along rays from R's centre, how far the bounds still hold (information
     only: the contract is R).
Run:  python3 tools/tilegen/nonobtuse_check.py [--grid N]
Standard library only.
"""
import math
import sys
from fractions import Fraction as F

BOUND = [(-1, -1), (0, -1), (1, -1), (1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0)]
FIXED = {9: (F(-1, 2), F(1, 2)), 10: (F(-1, 4), F(-1, 4)), 11: (F(1, 2), F(-1, 2))}
# Triangles (x = index 8), built from the text of Sec. 3.1:
#  - the four surrounding-box points (x, the two adjacent box centres, the diagonal
#    point halfway between its box centre and y) are joined to their boxes' outside
#    corners (1,1), (-1,1), (-1,-1), (1,-1);
#  - each point is joined to the points of the two orthogonally adjacent boxes;
#  - x is joined to the diagonal point.
TRIS = [
    ("x + outer side", (8, 3, 4)), ("x + outer side", (8, 4, 5)),
    ("x, adjacent centre, shared outer corner", (8, 5, 9)),
    ("x, adjacent centre, shared outer corner", (8, 11, 3)),
    ("x, adjacent centre, diagonal point", (8, 9, 10)),
    ("x, adjacent centre, diagonal point", (8, 10, 11)),
    ("fixed", (9, 5, 6)), ("fixed", (9, 6, 7)), ("fixed", (9, 7, 10)), ("fixed", (10, 7, 0)),
    ("fixed", (10, 0, 1)), ("fixed", (10, 1, 11)), ("fixed", (11, 1, 2)), ("fixed", (11, 2, 3)),
]


def points(x):
    pts = [(F(a), F(b)) if not isinstance(a, float) else (a, b) for a, b in BOUND]
    pts.append(x)
    for i in (9, 10, 11):
        p = FIXED[i]
        pts.append(p if not isinstance(x[0], float) else (float(p[0]), float(p[1])))
    return pts


def orient(a, b, c):
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])


def sq(a, b):
    return (a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2


def aspect_ok_exact(a, b, c, bound=2):
    ar = orient(a, b, c)
    return ar > 0 and max(sq(a, b), sq(b, c), sq(c, a)) <= bound * ar


def aspect(a, b, c):
    ar = orient(a, b, c)
    return math.inf if ar <= 0 else max(sq(a, b), sq(b, c), sq(c, a)) / ar


def max_angle(a, b, c):
    m = 0.0
    for o, u, v in ((a, b, c), (b, c, a), (c, a, b)):
        ux, uy, vx, vy = u[0] - o[0], u[1] - o[1], v[0] - o[0], v[1] - o[1]
        m = max(m, math.degrees(math.atan2(abs(ux * vy - uy * vx), ux * vx + uy * vy)))
    return m


def exact_check(x):
    pts = points(x)
    total = F(0)
    for name, (i, j, k) in TRIS:
        a, b, c = pts[i], pts[j], pts[k]
        assert aspect_ok_exact(a, b, c), (x, name, (i, j, k))
        # nonobtuse, exactly: every dot product of edge vectors at a vertex >= 0
        for o, u, v in ((a, b, c), (b, c, a), (c, a, b)):
            assert (u[0] - o[0]) * (v[0] - o[0]) + (u[1] - o[1]) * (v[1] - o[1]) >= 0
        total += orient(a, b, c)
    assert total == 8, total  # twice the area of G (= 4)
    # conforming: no vertex on the interior of an edge or inside a triangle
    for _, (i, j, k) in TRIS:
        for m, p in enumerate(pts):
            if m in (i, j, k):
                continue
            o1, o2, o3 = orient(pts[i], pts[j], p), orient(pts[j], pts[k], p), orient(pts[k], pts[i], p)
            assert not (o1 >= 0 and o2 >= 0 and o3 >= 0), (x, m, (i, j, k))
    # every interior edge has its twin, every boundary edge is used once
    de = {}
    for _, (i, j, k) in TRIS:
        for e in ((i, j), (j, k), (k, i)):
            assert e not in de
            de[e] = 1
    bed = set((i, (i + 1) % 8) for i in range(8))
    for (u, v) in de:
        assert (u, v) in bed or (v, u) in de, (u, v)
    assert all(e in de for e in bed)


def main():
    n = 401
    if "--grid" in sys.argv:
        n = int(sys.argv[sys.argv.index("--grid") + 1])
    lo, hi = F(1, 4), F(1, 2)
    corners = [(lo, lo), (lo, hi), (hi, lo), (hi, hi)]
    for c in corners:
        exact_check(c)
    # exact checks on a rational grid too (redundant given convexity, but cheap)
    m = 16
    for i in range(m + 1):
        for j in range(m + 1):
            exact_check((lo + (hi - lo) * F(i, m), lo + (hi - lo) * F(j, m)))
    print("exact: the 4 corners of R = [1/4,1/2]^2 (and a 17x17 rational grid) pass "
          "aspect <= 2, nonobtuse, area sum 4, conforming")
    worst = {}

    def visit(x):
        pts = points(x)
        for name, (i, j, k) in TRIS:
            a, b, c = pts[i], pts[j], pts[k]
            asp, ang = aspect(a, b, c), max_angle(a, b, c)
            w = worst.setdefault(name, [0.0, None, 0.0, None])
            if asp > w[0]:
                w[0], w[1] = asp, x
            if ang > w[2]:
                w[2], w[3] = ang, x
    for i in range(n):
        for j in range(n):
            visit((0.25 + 0.25 * i / (n - 1), 0.25 + 0.25 * j / (n - 1)))
    e = 4001
    for i in range(e):
        t = 0.25 + 0.25 * i / (e - 1)
        for x in ((t, 0.25), (t, 0.5), (0.25, t), (0.5, t)):
            visit(x)
    ok = True
    print("numeric: %dx%d grid over R plus %d samples on each edge of R" % (n, n, e))
    print("%-42s %10s %18s %10s %18s" % ("triangle class", "max aspect", "at x", "max angle", "at x"))
    for name, (a, ax, g, gx) in worst.items():
        print("%-42s %10.6f %18s %10.4f %18s" % (name, a, "(%.4f,%.4f)" % ax, g, "(%.4f,%.4f)" % gx))
        ok = ok and a <= 2 + 1e-12 and g <= 90 + 1e-12
    # extent of the valid region along rays from R's centre (information)
    cx = cy = 0.375
    ext = []
    for d in range(16):
        th = 2 * math.pi * d / 16
        r = 0.0
        while r < 1.0:
            x = (cx + (r + 0.001) * math.cos(th), cy + (r + 0.001) * math.sin(th))
            pts = points(x)
            if not all(aspect(pts[i], pts[j], pts[k]) <= 2 + 1e-12 for _, (i, j, k) in TRIS):
                break
            r += 0.001
        ext.append((round(math.degrees(th)), round(r, 3)))
    print("extent (direction deg, distance from (3/8,3/8) where aspect <= 2 still holds):", ext)
    print("RESULT:", "PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
