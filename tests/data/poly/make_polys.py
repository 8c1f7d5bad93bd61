#!/usr/bin/env python3
"""Writes the PSLG test inputs of tests/data/poly/ (python3 stdlib only).

    python3 tests/data/poly/make_polys.py        # from the repository root

Every generated .poly file starts with comment lines the tests read:
    # area A          exact domain area (polygon minus holes), from the exact doubles
    # min_angle D     smallest angle in degrees between segments at a vertex, inside
                      the domain (when known)
Files under bad/ (malformed: the reader must fail) and invalid/ (well-formed but not
a valid PSLG: validation must fail) start with
    # expect-line N   the line the message must name (bad/)
    # expect: TEXT    a substring the message must contain
Coordinates are written with %.17g so they round-trip exactly.
"""
import math
import os
from fractions import Fraction

HERE = os.path.dirname(os.path.abspath(__file__))


def ring_area(ring):
    """Exact signed area of a closed ring of float points (shoelace on Fractions)."""
    s = Fraction(0)
    n = len(ring)
    for i in range(n):
        x0, y0 = ring[i]
        x1, y1 = ring[(i + 1) % n]
        s += Fraction(x0) * Fraction(y1) - Fraction(x1) * Fraction(y0)
    return s / 2


def fmt(x):
    return "%.17g" % x


class Poly:
    def __init__(self, title):
        self.title = title
        self.pts = []
        self.segs = []
        self.seg_marks = []
        self.holes = []
        self.regions = []
        self.area = Fraction(0)
        self.min_angle = None

    def add_point(self, p):
        self.pts.append((float(p[0]), float(p[1])))
        return len(self.pts) - 1

    def add_ring(self, ring, marker=1, hole=False):
        """Closed ring of points; adds its exact area (+ outer, - hole)."""
        ids = [self.add_point(p) for p in ring]
        for i in range(len(ids)):
            self.segs.append((ids[i], ids[(i + 1) % len(ids)]))
            self.seg_marks.append(marker)
        a = abs(ring_area(self.pts[ids[0]:ids[-1] + 1]))
        self.area += -a if hole else a
        return ids

    def add_seg(self, i, j, marker=0):
        self.segs.append((i, j))
        self.seg_marks.append(marker)

    def write(self, name):
        path = os.path.join(HERE, name)
        with open(path, "w") as f:
            f.write("# %s\n" % self.title)
            f.write("# area %s\n" % fmt(float(self.area)))
            if self.min_angle is not None:
                f.write("# min_angle %s\n" % fmt(self.min_angle))
            f.write("# written by make_polys.py\n")
            f.write("%d 2 0 1\n" % len(self.pts))
            for i, (x, y) in enumerate(self.pts):
                f.write("%d %s %s 0\n" % (i + 1, fmt(x), fmt(y)))
            f.write("%d 1\n" % len(self.segs))
            for i, ((a, b), m) in enumerate(zip(self.segs, self.seg_marks)):
                f.write("%d %d %d %d\n" % (i + 1, a + 1, b + 1, m))
            f.write("%d\n" % len(self.holes))
            for i, (x, y) in enumerate(self.holes):
                f.write("%d %s %s\n" % (i + 1, fmt(x), fmt(y)))
            if self.regions:
                f.write("%d\n" % len(self.regions))
                for i, (x, y, attr, area) in enumerate(self.regions):
                    f.write("%d %s %s %s %s\n" % (i + 1, fmt(x), fmt(y), fmt(attr), fmt(area)))


def rect(x0, y0, x1, y1):
    return [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]


def square_with_holes():
    p = Poly("unit square with four square holes")
    p.add_ring(rect(0.0, 0.0, 1.0, 1.0))
    for (cx, cy, h) in [(0.25, 0.25, 0.1), (0.75, 0.25, 0.05), (0.25, 0.75, 0.15),
                        (0.7, 0.7, 0.2)]:
        p.add_ring(rect(cx - h, cy - h, cx + h, cy + h), marker=2, hole=True)
        p.holes.append((cx, cy))
    p.min_angle = 90.0
    p.write("square_holes4.poly")


def naca(t=0.12, n=60, chord=1.0, angle_deg=0.0, dx=0.0, dy=0.0):
    """Closed NACA 00xx profile, cosine spacing, sharp trailing edge, counterclockwise,
    scaled by chord, rotated by angle_deg (clockwise, nose up for positive) about the
    leading edge and moved to (dx, dy). Returns (ring, a point inside it)."""
    def yt(x):
        return 5 * t * (0.2969 * math.sqrt(x) - 0.1260 * x - 0.3516 * x ** 2 +
                        0.2843 * x ** 3 - 0.1036 * x ** 4)
    xs = [0.5 * (1 - math.cos(math.pi * i / n)) for i in range(n + 1)]  # 0 .. 1
    lower = [(x, -yt(x)) for x in xs]                 # LE -> TE along the lower side
    upper = [(x, yt(x)) for x in reversed(xs[1:-1])]  # TE -> LE along the upper side
    ca, sa = math.cos(math.radians(angle_deg)), math.sin(math.radians(angle_deg))

    def tr(x, y):
        x, y = x * chord, y * chord
        return (dx + ca * x + sa * y, dy - sa * x + ca * y)
    return [tr(x, y) for (x, y) in lower + upper], tr(0.3, 0.0)


def three_airfoils():
    p = Poly("three airfoil-like holes close together (slat, main, flap) in a box")
    p.add_ring(rect(-2.0, -2.0, 4.0, 2.0))
    for args in [(0.12, 30, 0.2, -25.0, -0.215, -0.03), (0.12, 60, 1.0, 0.0, 0.0, 0.0),
                 (0.10, 30, 0.3, 20.0, 1.02, -0.03)]:
        prof, inside = naca(*args)
        p.add_ring(prof, marker=2, hole=True)
        p.holes.append(inside)
    p.min_angle = 90.0  # the convex profiles face the domain with reflex angles only
    p.write("three_airfoils.poly")


def koch(level=4):
    a = [(0.0, 0.0), (1.0, 0.0), (0.5, math.sqrt(3) / 2)]
    pts = a
    for _ in range(level):
        nxt = []
        for i in range(len(pts)):
            (x0, y0), (x1, y1) = pts[i], pts[(i + 1) % len(pts)]
            dx, dy = (x1 - x0) / 3, (y1 - y0) / 3
            p1 = (x0 + dx, y0 + dy)
            p3 = (x0 + 2 * dx, y0 + 2 * dy)
            # outward bump (the triangle is counterclockwise, so outward is to the right)
            c, s = math.cos(-math.pi / 3), math.sin(-math.pi / 3)
            p2 = (p1[0] + c * dx - s * dy, p1[1] + s * dx + c * dy)
            nxt += [(x0, y0), p1, p2, p3]
        pts = nxt
    p = Poly("Koch snowflake, level %d" % level)
    p.add_ring(pts)
    p.min_angle = 60.0
    p.write("koch%d.poly" % level)


def comb(nslits=40, width=0.002, pitch=0.02, depth=0.8):
    W = pitch * (nslits + 1)
    ring = [(0.0, 0.0), (W, 0.0), (W, 1.0)]
    for k in range(nslits, 0, -1):
        xr = k * pitch + width / 2
        xl = k * pitch - width / 2
        ring += [(xr, 1.0), (xr, 1.0 - depth), (xl, 1.0 - depth), (xl, 1.0)]
    ring += [(0.0, 1.0)]
    p = Poly("comb with %d narrow slits of width %g" % (nslits, width))
    p.add_ring(ring)
    p.min_angle = 90.0
    p.write("comb.poly")


def star(npoints=8, tip_deg=15.0):
    R = 1.0
    half = math.radians(tip_deg / 2)
    t = math.tan(half)
    r = R * t / (math.sin(math.pi / npoints) + t * math.cos(math.pi / npoints))
    ring = []
    for k in range(npoints):
        th = 2 * math.pi * k / npoints
        ring.append((R * math.cos(th), R * math.sin(th)))
        th2 = th + math.pi / npoints
        ring.append((r * math.cos(th2), r * math.sin(th2)))
    p = Poly("%d-point star with %g-degree tips" % (npoints, tip_deg))
    p.add_ring(ring)
    p.min_angle = tip_deg
    p.write("star15.poly")


def sharp5():
    a = math.radians(5.0)
    ring = [(0.0, 0.0), (3.0, 0.0), (3.0, 0.5), (2 * math.cos(a), 2 * math.sin(a))]
    p = Poly("quadrilateral with a 5-degree angle at the origin")
    p.add_ring(ring)
    p.min_angle = 5.0
    p.write("sharp5.poly")


def close_holes(gap=1e-6):
    p = Poly("unit square with two square holes %g apart" % gap)
    p.add_ring(rect(0.0, 0.0, 1.0, 1.0))
    p.add_ring(rect(0.3, 0.4, 0.5, 0.6), marker=2, hole=True)
    p.add_ring(rect(0.5 + gap, 0.4, 0.7, 0.6), marker=3, hole=True)
    p.holes += [(0.4, 0.5), (0.6, 0.5)]
    p.min_angle = 90.0
    p.write("close_holes.poly")


def degree6_interface():
    p = Poly("two regions sharing an interface; a vertex of degree 6 on it")
    p.add_ring(rect(0.0, 0.0, 2.0, 1.0))           # points 0..3
    bottom = p.add_point((1.0, 0.0))
    top = p.add_point((1.0, 1.0))
    centre = p.add_point((1.0, 0.5))
    # split the outer bottom/top sides at the interface: replace segments 0 and 2
    p.segs[0] = (0, bottom)
    p.segs[2] = (2, top)
    p.add_seg(bottom, 1, 1)
    p.add_seg(top, 3, 1)
    p.add_seg(bottom, centre, 5)                  # the interface, two pieces
    p.add_seg(centre, top, 5)
    for q in [(0.5, 0.25), (0.5, 0.75), (1.5, 0.25), (1.5, 0.75)]:
        p.add_seg(centre, p.add_point(q), 0)       # dangling spokes
    p.regions += [(0.25, 0.5, 1.0, 0.01), (1.75, 0.5, 2.0, 0.05)]
    # the smallest angle is between the two spokes on one side of the centre
    p.min_angle = 2 * math.degrees(math.atan2(0.25, 0.5))
    p.write("degree6_interface.poly")


def literal(relpath, text):
    path = os.path.join(HERE, relpath)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def good_files():
    literal("good/comments_0based.poly", """# 0-based numbering, comments, blank lines, attributes, markers
# area 4
  4 2 1 1   # 4 vertices, 2-D, one attribute, markers

0 0 0   7.5 1
1 2 0   7.5 1 # trailing comment
2 2 2   7.5 2
3 0 2   7.5 2
4 1    # segments with markers
0 0 1 1
1 1 2 1

2 2 3 2
3 3 0 2
0       # no holes
2       # regions: one with an area bound, one without
0 1 1 3.5 0.25
1 1.5 1.5 4
""")
    literal("good/separate_node.node", """# vertices of separate_node.poly
4 2 0 0
1 0 0
2 1 0
3 1 1
4 0 1
""")
    literal("good/separate_node.poly", """# vertices come from separate_node.node
0 2 0 0
4 0
1 1 2
2 2 3
3 3 4
4 4 1
1
1 0.5 0.5
""")


BAD = {
    "nonnumeric.poly": (3, "x coordinate: expected a number", "3 2 0 0\n1 0 0\n2 abc 0\n3 0 1\n0 0\n0\n"),
    "truncated_vertices.poly": (4, "promised 4 points, found 2", "4 2 0 0\n1 0 0\n2 1 0\n"),
    "truncated_segments.poly": (7, "unexpected end of file",
                                "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n3 0\n1 1 2\n"),
    "wrong_count.poly": (8, "holes header has extra values", "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n2 0\n1 1 2\n2 2 3\n"
                         "3 3 1\n0\n"),
    "absurd_count.poly": (1, "bad count", "1000000000000 2 0 0\n1 0 0\n"),
    "negative_count.poly": (5, "negative", "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n-2 0\n"),
    "nan.poly": (2, "y coordinate is not finite", "3 2 0 0\n1 0 nan\n2 1 0\n3 0 1\n0 0\n0\n"),
    "inf.poly": (4, "x coordinate is not finite", "3 2 0 0\n1 0 0\n2 1 0\n3 -inf 1\n0 0\n0\n"),
    "missing_endpoint.poly": (7, "missing endpoint (line ends early)",
                              "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n2 0\n1 1 2\n2 3\n0\n"),
    "endpoint_range.poly": (7, "not a vertex",
                            "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n2 0\n1 1 2\n2 3 4\n0\n"),
    "endpoint_zero_in_1based.poly": (6, "not a vertex",
                                     "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n1 0\n1 0 2\n0\n"),
    "repeated_index.poly": (4, "point index 2 appears twice", "3 2 0 0\n1 0 0\n2 1 0\n2 0 1\n0 0\n0\n"),
    "segment_twice.poly": (8, "segment index 3 appears twice",
                           "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n3 0\n1 1 2\n3 2 3\n3 3 1\n0\n"),
    "segment_index_range.poly": (7, "segment index 5 out of range [1, 2]",
                                 "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n2 0\n1 1 2\n5 2 3\n0\n"),
    "region_twice.poly": (9, "region index 1 appears twice",
                          "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n0 0\n0\n2\n1 0.1 0.1 1\n1 0.2 0.2 1\n"),
    "first_index.poly": (2, "first point index must be 0 or 1", "2 2 0 0\n5 0 0\n6 1 0\n0 0\n0\n"),
    "dimension3.poly": (1, "dimension is 3", "3 3 0 0\n1 0 0 0\n2 1 0 0\n3 0 1 0\n0 0\n0\n"),
    "marker_count.poly": (1, "boundary markers 3 is out of range", "3 2 0 3\n1 0 0\n2 1 0\n3 0 1\n0 0\n0\n"),
    "extra_value.poly": (3, "unexpected trailing data", "3 2 0 0\n1 0 0\n2 1 0 9\n3 0 1\n0 0\n0\n"),
    "hole_short.poly": (7, "missing hole y", "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n0 0\n1\n1 0.2\n"),
    "region_short.poly": (8, "missing region attribute",
                          "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n0 0\n0\n1\n1 0.2 0.2\n"),
    "trailing.poly": (8, "after the last section",
                      "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n0 0\n0\n0\n1 2 3\n"),
    "float_count.poly": (1, "expected an integer, found '3.5'", "3.5 2 0 0\n1 0 0\n"),
    "no_node_file.poly": (2, "cannot be opened", "# vertices are in a .node that is missing\n"
                          "0 2 0 0\n0 0\n0\n"),
    "empty.poly": (2, "file is empty", "# nothing but a comment\n"),
}

INVALID = {
    "crossing.poly": ("segments 1 and 3 cross",
                      "4 2 0 0\n1 0 0\n2 1 1\n3 1 0\n4 0 1\n3 0\n1 1 2\n2 2 3\n3 3 4\n0\n"),
    "overlap.poly": ("overlap", "4 2 0 0\n1 0 0\n2 2 0\n3 1 0\n4 3 0\n2 0\n1 1 2\n2 3 4\n0\n"),
    "t_vertex.poly": ("passes through vertex 3",
                      "4 2 0 0\n1 0 0\n2 2 0\n3 1 0\n4 1 1\n2 0\n1 1 2\n2 3 4\n0\n"),
    "zero_length.poly": ("zero length",
                         "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n3 0\n1 1 2\n2 3 3\n3 2 3\n0\n"),
    "coincident.poly": ("zero length",
                        "4 2 0 0\n1 0 0\n2 1 0\n3 0 1\n4 1 0\n2 0\n1 1 2\n2 2 4\n0\n"),
    "duplicate.poly": ("duplicates segment 1",
                       "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n4 0\n1 1 2\n2 2 3\n3 3 1\n4 2 1\n0\n"),
    "hole_outside.poly": ("hole 1",
                          "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n3 0\n1 1 2\n2 2 3\n3 3 1\n1\n1 5 5\n"),
    "open_boundary.poly": ("enclose no part",
                           "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n3 0\n1 1 2\n2 2 3\n3 3 4\n0\n"),
    "endpoint_on_segment.poly": ("passes through vertex 4",
                                 "5 2 0 0\n1 0 0\n2 2 0\n3 2 2\n4 1 0\n5 1 -1\n4 0\n1 1 2\n"
                                 "2 2 3\n3 3 1\n4 4 5\n0\n"),
}


def main():
    square_with_holes()
    three_airfoils()
    koch(4)
    comb()
    star()
    sharp5()
    close_holes()
    degree6_interface()
    good_files()
    for name, (line, text, body) in BAD.items():
        # the expectation comments shift every line by 2
        literal("bad/" + name, "# expect-line %d\n# expect: %s\n%s" % (line + 2, text, body))
    for name, (text, body) in INVALID.items():
        literal("invalid/" + name, "# expect: %s\n%s" % (text, body))


if __name__ == "__main__":
    main()
