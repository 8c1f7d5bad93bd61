#!/usr/bin/env python3
"""Writes the PSLG inputs of the economy benchmark (bench/economy.sh) as Triangle
.poly files into a directory (python3 standard library only, deterministic).

    python3 bench/gen_poly.py OUTDIR          # writes OUTDIR/*.poly, lists them

The set:
    naca0012_n32, _n128, _n512  NACA 0012 airfoil (closed trailing edge, cosine
                                spacing, N points per surface) as a hole in the
                                box [-1,2] x [-1,1]
    comb_5, comb_20, comb_50    a comb: base 1 high, teeth 0.3 wide, 5 long, pitch 1
    koch_2, koch_3, koch_4      Koch snowflake, 3*4^L segments
    star_8_r0.5, star_20_r0.2,  star polygon: outer radius 1, inner radius r, tips
    star_50_r0.05               of angle about 2*atan(r*sin(pi/k)/(1-r*cos(pi/k)))
    holes_gap_1e-6, _1e-3       unit square with two square holes a gap G apart
    interface_regions           [0,2] x [0,1] split by the segment x = 1 into two
                                regions with attributes 1 and 2 (no area bounds)
    dangling                    unit square with open polylines and a lone segment
                                inside (not part of any cycle)
    l_shape                     L-shaped polygon (one re-entrant corner)
    staircase                   staircase polygon with 5 re-entrant corners
    circle_200                  circle polygon, 200 segments
    spiral_box                  Archimedean spiral open polyline (200 segments,
                                turn spacing ~0.18) inside the box [-1.2,1.2]^2

Coordinates are written with %.17g (exact round trip), vertices numbered from 1
with boundary markers. Every file is checked before it is written with an O(n^2)
test: no duplicate points, no two segments crossing or overlapping, no segment
passing through a vertex, segments meet only at shared endpoints, and every hole
point is inside its hole ring and on no segment (exact rational arithmetic on the
doubles written). A failed check is an error (exit 1), nothing is written for it.
"""
import math
import os
import sys
from fractions import Fraction


def fmt(x):
    return "%.17g" % x


class Poly:
    def __init__(self, name, title):
        self.name = name
        self.title = title
        self.pts = []
        self.segs = []
        self.marks = []
        self.holes = []       # (x, y, ring point list or None)
        self.regions = []     # (x, y, attribute)

    def add_point(self, p):
        self.pts.append((float(p[0]), float(p[1])))
        return len(self.pts) - 1

    def add_ring(self, ring, marker=1):
        ids = [self.add_point(p) for p in ring]
        for i in range(len(ids)):
            self.segs.append((ids[i], ids[(i + 1) % len(ids)]))
            self.marks.append(marker)
        return ids

    def add_polyline(self, line, marker=2):
        ids = [self.add_point(p) for p in line]
        for i in range(len(ids) - 1):
            self.segs.append((ids[i], ids[i + 1]))
            self.marks.append(marker)
        return ids

    def add_segment_ids(self, a, b, marker):
        self.segs.append((a, b))
        self.marks.append(marker)

    def add_hole(self, x, y, ring=None):
        self.holes.append((float(x), float(y), ring))

    def write(self, path):
        with open(path, "w") as f:
            f.write("# %s (qtmesh bench/gen_poly.py)\n" % self.title)
            f.write("%d 2 0 1\n" % len(self.pts))
            for i, (x, y) in enumerate(self.pts):
                f.write("%d %s %s 0\n" % (i + 1, fmt(x), fmt(y)))
            f.write("%d 1\n" % len(self.segs))
            for i, ((a, b), m) in enumerate(zip(self.segs, self.marks)):
                f.write("%d %d %d %d\n" % (i + 1, a + 1, b + 1, m))
            f.write("%d\n" % len(self.holes))
            for i, (x, y, _) in enumerate(self.holes):
                f.write("%d %s %s\n" % (i + 1, fmt(x), fmt(y)))
            if self.regions:
                f.write("%d\n" % len(self.regions))
                for i, (x, y, a) in enumerate(self.regions):
                    # attribute only: no maximum area, so that qtmesh (which always
                    # applies region bounds) and Triangle (only with -a) agree
                    f.write("%d %s %s %s\n" % (i + 1, fmt(x), fmt(y), fmt(a)))


# ---------------------------------------------------------------------------
# exact checks


def orient(a, b, c):
    """Sign of the exact orientation of the float points a, b, c."""
    ax, ay = Fraction(a[0]), Fraction(a[1])
    d = (Fraction(b[0]) - ax) * (Fraction(c[1]) - ay) - (Fraction(b[1]) - ay) * (Fraction(c[0]) - ax)
    return (d > 0) - (d < 0)


def on_closed_segment(p, a, b):
    """p on the closed segment ab (exact)."""
    if orient(a, b, p) != 0:
        return False
    return min(a[0], b[0]) <= p[0] <= max(a[0], b[0]) and min(a[1], b[1]) <= p[1] <= max(a[1], b[1])


def bbox(a, b):
    return (min(a[0], b[0]), min(a[1], b[1]), max(a[0], b[0]), max(a[1], b[1]))


def boxes_meet(p, q):
    return p[0] <= q[2] and q[0] <= p[2] and p[1] <= q[3] and q[1] <= p[3]


def point_in_ring(p, ring):
    """Even-odd test (exact); p must not be on the ring."""
    inside = False
    n = len(ring)
    for i in range(n):
        a, b = ring[i], ring[(i + 1) % n]
        if (a[1] > p[1]) != (b[1] > p[1]):
            # x of the crossing compared with p.x, exactly
            s = orient(a, b, p) if b[1] > a[1] else -orient(a, b, p)
            if s > 0:
                inside = not inside
    return inside


def check(poly):
    """Raises ValueError naming the first problem found."""
    pts, segs = poly.pts, poly.segs
    seen = {}
    for i, p in enumerate(pts):
        if p in seen:
            raise ValueError("points %d and %d coincide at %r" % (seen[p] + 1, i + 1, p))
        seen[p] = i
    boxes = [bbox(pts[a], pts[b]) for a, b in segs]
    for i, (a, b) in enumerate(segs):
        if a == b:
            raise ValueError("segment %d has zero length" % (i + 1))
    # vertex on a segment's closed interior (also catches T-junctions and overlaps)
    for i, (a, b) in enumerate(segs):
        bx = boxes[i]
        for v, p in enumerate(pts):
            if v == a or v == b:
                continue
            if bx[0] <= p[0] <= bx[2] and bx[1] <= p[1] <= bx[3] and on_closed_segment(p, pts[a], pts[b]):
                raise ValueError("segment %d passes through vertex %d at %r" % (i + 1, v + 1, p))
    # proper crossings and duplicate segments
    keyset = {}
    for i, (a, b) in enumerate(segs):
        k = (min(a, b), max(a, b))
        if k in keyset:
            raise ValueError("segment %d duplicates segment %d" % (i + 1, keyset[k] + 1))
        keyset[k] = i
    n = len(segs)
    for i in range(n):
        a, b = segs[i]
        for j in range(i + 1, n):
            c, d = segs[j]
            if not boxes_meet(boxes[i], boxes[j]):
                continue
            if len({a, b, c, d}) < 4:
                continue  # share an endpoint; overlap would put a vertex on a segment (checked)
            pa, pb, pc, pd = pts[a], pts[b], pts[c], pts[d]
            o1, o2 = orient(pa, pb, pc), orient(pa, pb, pd)
            o3, o4 = orient(pc, pd, pa), orient(pc, pd, pb)
            if o1 * o2 < 0 and o3 * o4 < 0:
                raise ValueError("segments %d and %d cross" % (i + 1, j + 1))
            # touching cases (an endpoint on the other segment) were caught above
    for h, (x, y, ring) in enumerate(poly.holes):
        p = (x, y)
        for i, (a, b) in enumerate(segs):
            if on_closed_segment(p, pts[a], pts[b]):
                raise ValueError("hole %d is on segment %d" % (h + 1, i + 1))
        if ring is not None and not point_in_ring(p, [pts[k] for k in ring]):
            raise ValueError("hole %d is not inside its hole ring" % (h + 1))
    for r, (x, y, _) in enumerate(poly.regions):
        for i, (a, b) in enumerate(segs):
            if on_closed_segment((x, y), pts[a], pts[b]):
                raise ValueError("region %d is on segment %d" % (r + 1, i + 1))


# ---------------------------------------------------------------------------
# shapes


def box_ring(x0, y0, x1, y1):
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]


def naca0012(n):
    """Closed-trailing-edge NACA 0012, n points per surface, cosine spacing; ring
    from the trailing edge (1,0) over the upper surface to the leading edge (0,0)
    and back along the lower surface (counterclockwise is not required)."""
    def yt(x):
        return 0.6 * (0.2969 * math.sqrt(x) - 0.1260 * x - 0.3516 * x * x
                      + 0.2843 * x ** 3 - 0.1036 * x ** 4)
    xs = [0.5 * (1.0 - math.cos(math.pi * i / n)) for i in range(n + 1)]  # 0 .. 1
    ring = [(1.0, 0.0)]
    for i in range(n - 1, 0, -1):
        ring.append((xs[i], yt(xs[i])))
    ring.append((0.0, 0.0))
    for i in range(1, n):
        ring.append((xs[i], -yt(xs[i])))
    return ring


def make_naca(n):
    p = Poly("naca0012_n%d" % n, "NACA 0012, %d points per surface, in the box [-1,2]x[-1,1]" % n)
    p.add_ring(box_ring(-1.0, -1.0, 2.0, 1.0), 1)
    ids = p.add_ring(naca0012(n), 2)
    p.add_hole(0.3, 0.0, ids)
    return p


def make_comb(t):
    w, L = 0.3, 5.0
    W = (t - 1) + w
    ring = [(0.0, 0.0), (W, 0.0)]
    for i in range(t - 1, -1, -1):
        if i != t - 1:
            ring.append((i + w, 1.0))
        ring.append((i + w, 1.0 + L))
        ring.append((float(i), 1.0 + L))
        if i != 0:
            ring.append((float(i), 1.0))
    p = Poly("comb_%d" % t, "comb with %d teeth (width %g, length %g, pitch 1)" % (t, w, L))
    p.add_ring(ring, 1)
    return p


def koch(level):
    h = math.sqrt(3.0) / 2.0
    pts = [(0.0, 0.0), (0.5, h), (1.0, 0.0)]  # clockwise triangle: bumps point outward
    for _ in range(level):
        new = []
        n = len(pts)
        for i in range(n):
            (x0, y0), (x1, y1) = pts[i], pts[(i + 1) % n]
            dx, dy = (x1 - x0) / 3.0, (y1 - y0) / 3.0
            a = (x0 + dx, y0 + dy)
            b = (x0 + 2 * dx, y0 + 2 * dy)
            # apex: rotate (dx,dy) by +60 degrees from a (outward for a clockwise ring)
            c = (a[0] + 0.5 * dx - h * dy, a[1] + h * dx + 0.5 * dy)
            new += [(x0, y0), a, c, b]
        pts = new
    return pts


def make_koch(level):
    p = Poly("koch_%d" % level, "Koch snowflake level %d (%d segments)" % (level, 3 * 4 ** level))
    p.add_ring(koch(level), 1)
    return p


def make_star(k, r):
    ring = []
    for i in range(2 * k):
        a = math.pi / 2 + math.pi * i / k
        rad = 1.0 if i % 2 == 0 else r
        ring.append((rad * math.cos(a), rad * math.sin(a)))
    tip = 2 * math.degrees(math.atan2(r * math.sin(math.pi / k), 1 - r * math.cos(math.pi / k)))
    p = Poly("star_%d_r%g" % (k, r), "star, %d tips, inner radius %g, tip angle %.3g deg" % (k, r, tip))
    p.add_ring(ring, 1)
    return p


def make_holes_gap(gexp):
    g = 10.0 ** gexp
    p = Poly("holes_gap_1e%d" % gexp, "unit square with two square holes %g apart" % g)
    p.add_ring(box_ring(0.0, 0.0, 1.0, 1.0), 1)
    a = p.add_ring(box_ring(0.2, 0.3, 0.5 - g / 2, 0.7), 2)
    b = p.add_ring(box_ring(0.5 + g / 2, 0.3, 0.8, 0.7), 3)
    p.add_hole(0.35, 0.5, a)
    p.add_hole(0.65, 0.5, b)
    return p


def make_interface():
    p = Poly("interface_regions", "[0,2]x[0,1] split by the interface x = 1 into regions 1 and 2")
    ids = p.add_ring([(0.0, 0.0), (1.0, 0.0), (2.0, 0.0), (2.0, 1.0), (1.0, 1.0), (0.0, 1.0)], 1)
    p.add_segment_ids(ids[1], ids[4], 4)
    p.regions = [(0.5, 0.5, 1.0), (1.5, 0.5, 2.0)]
    return p


def make_dangling():
    p = Poly("dangling", "unit square with dangling open polylines inside")
    p.add_ring(box_ring(0.0, 0.0, 1.0, 1.0), 1)
    p.add_polyline([(0.2, 0.2), (0.4, 0.3), (0.5, 0.6), (0.45, 0.8)], 2)
    p.add_polyline([(0.6, 0.15), (0.85, 0.4)], 3)
    p.add_polyline([(0.7, 0.9), (0.75, 0.6), (0.9, 0.7), (0.8, 0.55)], 4)
    return p


def make_l_shape():
    p = Poly("l_shape", "L-shaped polygon (re-entrant corner at (1,1))")
    p.add_ring([(0.0, 0.0), (2.0, 0.0), (2.0, 1.0), (1.0, 1.0), (1.0, 2.0), (0.0, 2.0)], 1)
    return p


def make_staircase():
    ring = [(0.0, 0.0), (6.0, 0.0)]
    for i in range(6, 0, -1):
        ring.append((float(i), float(7 - i)))
        ring.append((float(i - 1), float(7 - i)))
    p = Poly("staircase", "staircase polygon, 5 re-entrant corners")
    p.add_ring(ring, 1)
    return p


def make_circle(m):
    ring = [(math.cos(2 * math.pi * i / m), math.sin(2 * math.pi * i / m)) for i in range(m)]
    p = Poly("circle_%d" % m, "circle polygon, %d segments" % m)
    p.add_ring(ring, 1)
    return p


def make_spiral(m):
    turns = 5.0
    r0, r1 = 0.1, 1.0
    line = []
    for i in range(m + 1):
        t = 2 * math.pi * turns * i / m
        r = r0 + (r1 - r0) * i / m
        line.append((r * math.cos(t), r * math.sin(t)))
    p = Poly("spiral_box", "Archimedean spiral open polyline (%d segments, %g turns) in a box" % (m, turns))
    p.add_ring(box_ring(-1.2, -1.2, 1.2, 1.2), 1)
    p.add_polyline(line, 2)
    return p


def all_polys():
    out = [make_naca(n) for n in (32, 128, 512)]
    out += [make_comb(t) for t in (5, 20, 50)]
    out += [make_koch(l) for l in (2, 3, 4)]
    out += [make_star(8, 0.5), make_star(20, 0.2), make_star(50, 0.05)]
    out += [make_holes_gap(-6), make_holes_gap(-3)]
    out += [make_interface(), make_dangling(), make_l_shape(), make_staircase()]
    out += [make_circle(200), make_spiral(200)]
    return out


def main():
    if len(sys.argv) != 2 or sys.argv[1] in ("-h", "--help"):
        sys.stderr.write("usage: gen_poly.py OUTDIR\n")
        return 2
    outdir = sys.argv[1]
    os.makedirs(outdir, exist_ok=True)
    bad = 0
    for p in all_polys():
        try:
            check(p)
        except ValueError as e:
            sys.stderr.write("gen_poly: %s: not a valid PSLG: %s\n" % (p.name, e))
            bad += 1
            continue
        path = os.path.join(outdir, p.name + ".poly")
        p.write(path)
        print("%s %d points %d segments %d holes" % (path, len(p.pts), len(p.segs), len(p.holes)))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
