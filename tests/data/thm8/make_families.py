#!/usr/bin/env python3
"""Writes the Theorem 8 test families of tests/data/thm8/ (python3 stdlib only).

    python3 tests/data/thm8/make_families.py      # from the repository root

Each family stresses one place where Theorem 8 (every angle beta > 0: new angles
>= min(18.43, beta), aspect <= max(5, 1/sin beta)) used to be refused or wrong:
  wedge_B_pt_D    a triangle with a B-degree apex, an interior point at D (relative to
                  the leg length) from the apex on the bisector
  wedge_B_seg_D   the same with a dangling constraint segment from D to 0.5 on it
  wedge_B_chord_D a free constraint segment across the wedge at distance D
  fan_K_B         K acute wedges of B degrees at one vertex (interfaces between them)
  iface_B         a square split by a segment from a corner: a B-degree wedge with one
                  interface leg, two regions
  iface2_B        a B-degree wedge whose two legs are both interfaces
  notch_B         a B-degree notch cut into a square (domain on both sides of it)
  notch_corner_B  the same notch next to a 41-degree corner
  touch_*         components touching at a vertex
  lake            a lake with two islands and a 0.25-degree shore corner
  spiral_N        an open N-segment spiral polyline in a box
The manifest (families.txt) lists: file, beta (the smallest input angle opening into
the domain, degrees, computed here from the written doubles), and the vertex limit the
test gives (--max-vertices: bounded run time). Coordinates use %.17g (exact round trip).
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
MANIFEST = []


def write(name, pts, segs, holes=(), regions=(), comment="", limit=2000000, beta=None, expect=""):
    path = os.path.join(HERE, name + ".poly")
    with open(path, "w") as f:
        f.write("# %s\n# written by make_families.py\n" % comment)
        f.write("%d 2 0 0\n" % len(pts))
        for i, (x, y) in enumerate(pts):
            f.write("%d %.17g %.17g\n" % (i + 1, x, y))
        f.write("%d 1\n" % len(segs))
        for i, (a, b) in enumerate(segs):
            f.write("%d %d %d 1\n" % (i + 1, a + 1, b + 1))
        f.write("%d\n" % len(holes))
        for i, (x, y) in enumerate(holes):
            f.write("%d %.17g %.17g\n" % (i + 1, x, y))
        if regions:
            f.write("%d\n" % len(regions))
            for i, (x, y, a) in enumerate(regions):
                f.write("%d %.17g %.17g %g 0\n" % (i + 1, x, y, a))
    MANIFEST.append((name, beta, limit, expect))


def ang(p, a, b):
    """Angle at p from a to b, degrees, in (0, 360)."""
    t = math.atan2(b[1] - p[1], b[0] - p[0]) - math.atan2(a[1] - p[1], a[0] - p[0])
    d = math.degrees(t)
    while d <= 0:
        d += 360
    return d


def polar(r, deg, c=(0.0, 0.0)):
    return (c[0] + r * math.cos(math.radians(deg)), c[1] + r * math.sin(math.radians(deg)))


def wedges():
    for B in (0.1, 0.5, 1, 2, 3, 5, 8, 11.5, 15, 18):
        A, P, Q = (0.0, 0.0), (1.0, 0.0), polar(1.0, B)
        beta = ang(A, P, Q)
        for D in (1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6):
            tag = "%g_%g" % (B, D)
            c = polar(D, B / 2)
            write("wedge_%s_pt" % tag, [A, P, Q, c], [(0, 1), (1, 2), (2, 0)],
                  comment="%g-degree wedge, a point at %g of the leg from the apex" % (B, D), beta=beta)
            e = polar(0.5, B / 2)
            write("wedge_%s_seg" % tag, [A, P, Q, c, e], [(0, 1), (1, 2), (2, 0), (3, 4)],
                  comment="%g-degree wedge, a dangling segment from %g to 0.5" % (B, D), beta=beta)
            # across the wedge at distance D: from 0.2 to 0.8 of the width
            w0, w1 = polar(D, B * 0.2), polar(D, B * 0.8)
            write("wedge_%s_chord" % tag, [A, P, Q, w0, w1], [(0, 1), (1, 2), (2, 0), (3, 4)],
                  comment="%g-degree wedge, a chord at distance %g" % (B, D), beta=min(beta, 180.0))


def fans():
    for K, B in ((2, 5), (3, 5), (3, 10), (4, 3), (2, 15)):
        A = (0.0, 0.0)
        ends = [polar(1.0, B * k) for k in range(K + 1)]
        pts = [A] + ends
        segs = [(0, k + 1) for k in range(K + 1)] + [(k + 1, k + 2) for k in range(K)]
        beta = min(ang(A, ends[k], ends[k + 1]) for k in range(K))
        write("fan_%d_%g" % (K, B), pts, segs, comment="%d wedges of %g degrees at one vertex" % (K, B), beta=beta)


def ifaces():
    for B in (2, 5, 11.5, 15):
        t = math.tan(math.radians(B))
        pts = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0), (1.0, t)]
        segs = [(0, 1), (1, 4), (4, 2), (2, 3), (3, 0), (0, 4)]
        beta = ang(pts[0], pts[1], pts[4])
        write("iface_%g" % B, pts, segs, regions=[(0.9, 0.5 * t, 1), (0.1, 0.5, 2)],
              comment="square split by a segment from a corner: a %g-degree wedge, interface leg" % B, beta=beta)
        # both legs interfaces: the B-degree wedge between two segments from the corner
        t2 = math.tan(math.radians(20 + B))
        t1 = math.tan(math.radians(20))
        pts = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0), (1.0, t1), (1.0, t2)]
        segs = [(0, 1), (1, 4), (4, 5), (5, 2), (2, 3), (3, 0), (0, 4), (0, 5)]
        beta = min(ang(pts[0], pts[4], pts[5]), ang(pts[0], pts[1], pts[4]))
        write("iface2_%g" % B, pts, segs,
              regions=[(0.9, 0.5 * t1, 1), (0.95, 0.5 * (t1 + t2), 2), (0.1, 0.5, 3)],
              comment="a %g-degree wedge whose two legs are interfaces" % B, beta=beta)


def side_fans():
    # segments from a point on the bottom side of a square: wedges (90 - B, B, 90) with
    # two interface legs around the B wedge, and (B, 180 - B) with one
    for B in (2, 5, 11.5):
        S = (0.5, 0.0)
        u, w = polar(0.5, 90.0 - B, S), polar(0.5, 90.0, S)
        pts = [(0.0, 0.0), S, (1.0, 0.0), (1.0, 1.0), (0.0, 1.0), u, w]
        segs = [(0, 1), (1, 2), (2, 3), (3, 4), (4, 0), (1, 5), (1, 6)]
        write("side_fan_%g" % B, pts, segs, comment="wedges 90-B, B, 90 at a point of a side (B = %g)" % B,
              beta=ang(S, u, w))
        u = polar(0.5, B, S)
        pts = [(0.0, 0.0), S, (1.0, 0.0), (1.0, 1.0), (0.0, 1.0), u]
        segs = [(0, 1), (1, 2), (2, 3), (3, 4), (4, 0), (1, 5)]
        write("side_iface_%g" % B, pts, segs, comment="a dangling segment at %g degrees to a side" % B,
              beta=ang(S, (1.0, 0.0), u))
    # a dangling polyline in a square turning by 180 - B at its middle vertex: the
    # wedges B and 360 - B there are one cyclic run (the wide one split in five)
    for B in (3, 10):
        c = (0.5, 0.5)
        p0, p1 = polar(0.3, 200.0, c), polar(0.3, 200.0 + B, c)
        pts = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0), p0, c, p1]
        segs = [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6)]
        write("turn_%g" % B, pts, segs, comment="a dangling polyline with a %g-degree turn" % B,
              beta=ang(c, p0, p1))


def notches():
    for B in (0.5, 1.15, 3, 10):
        # a notch entering a square from its bottom side, its tip (0.5, 0.6) inside:
        # the domain on both sides of the notch, angle B at the tip (outside the domain)
        hw = 0.6 * math.tan(math.radians(B / 2))
        tip = (0.5, 0.6)
        pts = [(0.0, 0.0), (0.5 - hw, 0.0), tip, (0.5 + hw, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
        segs = [(i, (i + 1) % 7) for i in range(7)]
        beta = min(ang(pts[i], pts[(i + 1) % 7], pts[i - 1]) for i in range(7))
        write("notch_%g" % B, pts, segs, comment="a %g-degree notch in a square, the domain on both sides" % B,
              beta=beta)
        # the same notch, its tip inside the 41-degree corner of a quadrilateral
        c = polar(1.6, 41.0)
        tipd = polar(0.45, 20.0)
        d = math.atan2(tipd[1], tipd[0] - 0.5)  # mouth centre (0.5, 0) towards the tip
        L = math.hypot(tipd[0] - 0.5, tipd[1])
        hw = L * math.tan(math.radians(B / 2)) / math.sin(d)
        pts = [(0.0, 0.0), (0.5 - hw, 0.0), tipd, (0.5 + hw, 0.0), (1.6, 0.0), (1.6, 1.2), c]
        segs = [(i, (i + 1) % 7) for i in range(7)]
        beta = min(ang(pts[i], pts[(i + 1) % 7], pts[i - 1]) for i in range(7))
        write("notch_corner_%g" % B, pts, segs, comment="a %g-degree notch next to a 41-degree corner" % B,
              beta=beta)


def touching():
    # two squares touching at a corner (a bowtie of squares): one PSLG, two components
    pts = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0), (2.0, 1.0), (2.0, 2.0), (1.0, 2.0)]
    segs = [(0, 1), (1, 2), (2, 3), (3, 0), (2, 4), (4, 5), (5, 6), (6, 2)]
    write("touch_squares", pts, segs, comment="two squares touching at a corner", beta=90.0)
    for B in (5, 20):
        # two thin triangles touching at their apex (bowtie)
        A = (0.0, 0.0)
        p, q = polar(1.0, -B / 2), polar(1.0, B / 2)
        r, s = polar(1.0, 180 - B / 2), polar(1.0, 180 + B / 2)
        pts = [A, p, q, r, s]
        segs = [(0, 1), (1, 2), (2, 0), (0, 3), (3, 4), (4, 0)]
        write("touch_bowtie_%g" % B, pts, segs, comment="two %g-degree triangles touching at the apex" % B,
              beta=ang(A, p, q))
    # a square hole touching the outer square at a vertex... from inside: a diamond hole
    # whose corner is on... (vertices shared): the outer square and a triangular hole
    # sharing the vertex (0, 0)
    pts = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0), (0.5, 0.2), (0.2, 0.5)]
    segs = [(0, 1), (1, 2), (2, 3), (3, 0), (0, 4), (4, 5), (5, 0)]
    beta = min(ang(pts[0], pts[1], pts[4]), ang(pts[0], pts[5], pts[3]))
    write("touch_hole", pts, segs, holes=[(0.25, 0.25)], comment="a hole touching the boundary at a vertex",
          beta=beta)


def lake():
    # the lake (domain): a 12-gon shore with a sharp bay of 0.25 degrees at (1, 0), and
    # two islands (holes)
    shore = []
    n = 12
    for k in range(n):
        shore.append(polar(1.0 + 0.1 * math.sin(3 * k), 360.0 * k / n))
    # replace vertex 0 by a spike: tip far out, two sides 0.25 degrees apart
    tip = (1.8, 0.0)
    a = polar(1.0, 0.0)
    half = math.radians(0.125)
    L = 0.8
    p1 = (tip[0] - L * math.cos(half), -L * math.sin(half))
    p2 = (tip[0] - L * math.cos(half), L * math.sin(half))
    ring = [p1, tip, p2] + shore[1:]
    pts = list(ring)
    nr = len(ring)
    segs = [(i, (i + 1) % nr) for i in range(nr)]
    holes = []
    for cx, cy, r in ((-0.3, 0.2, 0.2), (0.3, -0.4, 0.15)):
        b = len(pts)
        for k in range(6):
            pts.append(polar(r, 60.0 * k, (cx, cy)))
        segs += [(b + k, b + (k + 1) % 6) for k in range(6)]
        holes.append((cx, cy))
    beta = min(ang(ring[i], ring[(i + 1) % nr], ring[i - 1]) for i in range(nr))
    write("lake", pts, segs, holes=holes, comment="a lake with two islands and a 0.25-degree shore corner",
          beta=beta)


def spiral(N):
    # an open polyline spiral r = 0.05 + 0.4 t / (8 pi) in the box [-1, 1]^2
    pts = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
    segs = [(0, 1), (1, 2), (2, 3), (3, 0)]
    turns = 8
    for k in range(N + 1):
        t = 2 * math.pi * turns * k / N
        r = 0.05 + 0.85 * k / N
        pts.append((r * math.cos(t), r * math.sin(t)))
    segs += [(4 + k, 5 + k) for k in range(N)]
    # smallest angle between consecutive spiral segments (the polyline's own turn)
    beta = 90.0
    for k in range(1, N):
        p, a, b = pts[4 + k], pts[3 + k], pts[5 + k]
        d = ang(p, a, b)
        beta = min(beta, d, 360 - d)
    # still refused (exit 4): a warped box next to a polyline vertex misses the bound
    write("spiral_%d" % N, pts, segs, comment="an open %d-segment spiral polyline in a box" % N, beta=beta,
          expect=" refuse 4")


def offset_wedge():
    # fuzz/known/offset_wedge.poly: a 4.76-degree wedge 1.2e-4 long at (1e6, 1e6); a
    # point rounded onto its slanted leg is up to 1.6e-10 off it, more than 1e-9 of its
    # diameter: refused as too coarse (exit 1), never meshed wrongly
    pts = [(1000000.0, 1000000.0), (1000000.00012, 1000000.0), (1000000.00012, 1000000.00001)]
    write("offset_wedge", pts, [(0, 1), (1, 2), (2, 0)], comment="a 4.76-degree wedge at 1e6 offset",
          beta=ang(pts[0], pts[1], pts[2]), expect=" refuse 1")


def main():
    for f in os.listdir(HERE):
        if f.endswith(".poly"):
            os.remove(os.path.join(HERE, f))
    wedges()
    fans()
    ifaces()
    side_fans()
    notches()
    touching()
    lake()
    spiral(800)
    offset_wedge()
    with open(os.path.join(HERE, "families.txt"), "w") as f:
        f.write("# file beta max_vertices (make_families.py)\n")
        for name, beta, limit, expect in MANIFEST:
            f.write("%s %.17g %d%s\n" % (name, beta if beta is not None else 90.0, limit, expect))


main()
