"""Shared geometry for the acute tiles of Theorem 4 (Bern-Eppstein-Gilbert 1994, Sec. 4).

Everything here is exact: coordinates are fractions.Fraction, all tests are rational.
Standard library only.

Conventions
-----------
* The box is the unit square [0,1]^2.
* A label string has 4 letters, one per side, clockwise from the top:
  labels[0] = top, labels[1] = right, labels[2] = bottom, labels[3] = left.
* Deformation of a side of length 1 (paper, Sec. 4):
    c: 2 equal segments, the midpoint moved OUT of the box by 1/6;
    a: 4 equal segments, the points at 1/4 and 3/4 moved INTO the box by 1/12
       (= the c-deformation of the half-size neighbours), the midpoint stays;
    b: 3 equal straight segments.
* Boundary vertices are listed counterclockwise starting at the corner (0,0):
  bottom side (left to right), right side (bottom to top), top side (right to
  left), left side (top to bottom).  Each boundary vertex carries a perimeter
  key: its arclength position along the undeformed square boundary, measured
  counterclockwise from (0,0), in units of 1/12 of a side (0..47).  Corners
  have keys 0, 12, 24, 36.  Two tiles sharing a side agree on the vertices of
  that side; the key is the exact combinatorial name of such a vertex.
"""
from fractions import Fraction as F

# side index in label order (top, right, bottom, left) -> start corner, end corner
# (counterclockwise traversal), outward normal, start key
SIDES_CCW = [  # traversal order: bottom, right, top, left
    (2, (0, 0), (1, 0), (0, -1), 0),
    (1, (1, 0), (1, 1), (1, 0), 12),
    (0, (1, 1), (0, 1), (0, 1), 24),
    (3, (0, 1), (0, 0), (-1, 0), 36),
]

CANONICAL = ["aaaa", "abbb", "aabb", "abab", "aaab", "abcb", "bbbb", "bbcc", "bbbc"]

ASPECT_MAX = F(5, 3)
ASPECT2_MAX = ASPECT_MAX * ASPECT_MAX  # 25/9
# angle bounds (degrees) claimed by the paper
ANGLE_MIN_DEG = 36.86989764584402  # atan(3/4)
ANGLE_MAX_DEG = 80.0
# Rational stand-in for cos(80 deg) = 0.17364817766...: a number slightly ABOVE it, so
# that cos(angle) >= COS80_UP implies angle < 80 deg.
COS80_UP = F(17365, 100000)


def side_points(label, p, q, n):
    """Points strictly inside one deformed side from corner p to corner q, in order,
    with their offsets along the side in 1/12 units."""
    p = (F(p[0]), F(p[1]))
    q = (F(q[0]), F(q[1]))
    d = (q[0] - p[0], q[1] - p[1])
    out = []
    if label == "b":
        for k in (1, 2):
            t = F(k, 3)
            out.append(((p[0] + d[0] * t, p[1] + d[1] * t), 4 * k))
    elif label == "c":
        t = F(1, 2)
        out.append(((p[0] + d[0] * t + F(n[0], 6), p[1] + d[1] * t + F(n[1], 6)), 6))
    elif label == "a":
        for k in (1, 2, 3):
            t = F(k, 4)
            s = F(-1, 12) if k != 2 else F(0)
            out.append(((p[0] + d[0] * t + n[0] * s, p[1] + d[1] * t + n[1] * s), 3 * k))
    else:
        raise ValueError("bad label %r" % label)
    return out


def boundary(labels):
    """Deformed boundary of a box with the given labels (clockwise from top).
    Returns (points, keys): counterclockwise from (0,0), exact coordinates."""
    pts, keys = [], []
    for side, p, q, n, k0 in SIDES_CCW:
        pts.append((F(p[0]), F(p[1])))
        keys.append(k0)
        for pt, off in side_points(labels[side], p, q, n):
            pts.append(pt)
            keys.append(k0 + off)
    return pts, keys


# ---------------------------------------------------------------- exact predicates
def sub(a, b):
    return (a[0] - b[0], a[1] - b[1])


def cross(u, v):
    return u[0] * v[1] - u[1] * v[0]


def dot(u, v):
    return u[0] * v[0] + u[1] * v[1]


def orient(a, b, c):
    return cross(sub(b, a), sub(c, a))


def area2(a, b, c):
    return orient(a, b, c)


def sqlen(u):
    return u[0] * u[0] + u[1] * u[1]


def aspect2(a, b, c):
    """Square of the aspect ratio: (longest^2 / (2*area))^2 = longest^4 / (area2)^2."""
    l2 = max(sqlen(sub(b, a)), sqlen(sub(c, b)), sqlen(sub(a, c)))
    ar2 = orient(a, b, c)
    return (l2 * l2) / (ar2 * ar2)


def aspect_le(a, b, c, bound):
    """Exact test aspect(a,b,c) <= bound (bound rational >0), for CCW a,b,c:
    longest^2 <= bound * (2*area)."""
    l2 = max(sqlen(sub(b, a)), sqlen(sub(c, b)), sqlen(sub(a, c)))
    ar2 = orient(a, b, c)
    return ar2 > 0 and l2 <= bound * ar2


def angle_ge_atan34(o, u, v):
    """Exact: angle at o of triangle (o,u,v) >= atan(3/4) = 36.8699 deg.
    For dot <= 0 the angle is >= 90.  Otherwise tan(angle) = |cross|/dot >= 3/4
    iff 4|cross| >= 3 dot."""
    a, b = sub(u, o), sub(v, o)
    d = dot(a, b)
    return d <= 0 or 4 * abs(cross(a, b)) >= 3 * d


def angle_lt_80(o, u, v):
    """Exact sufficient test for angle at o < 80 deg: cos(angle) >= COS80_UP > cos 80,
    i.e. dot > 0 and dot^2 >= COS80_UP^2 |a|^2 |b|^2."""
    a, b = sub(u, o), sub(v, o)
    d = dot(a, b)
    return d > 0 and d * d >= COS80_UP * COS80_UP * sqlen(a) * sqlen(b)


def on_segment_interior(p, a, b):
    if orient(a, b, p) != 0:
        return False
    return dot(sub(p, a), sub(b, a)) > 0 and dot(sub(p, b), sub(a, b)) > 0


def polygon_area2(poly):
    s = F(0)
    n = len(poly)
    for i in range(n):
        s += cross(poly[i], poly[(i + 1) % n])
    return s


def point_in_triangle_strict(p, a, b, c):
    return orient(a, b, p) > 0 and orient(b, c, p) > 0 and orient(c, a, p) > 0


def segments_cross_properly(a, b, c, d):
    o1, o2 = orient(a, b, c), orient(a, b, d)
    o3, o4 = orient(c, d, a), orient(c, d, b)
    return ((o1 > 0 and o2 < 0) or (o1 < 0 and o2 > 0)) and \
           ((o3 > 0 and o4 < 0) or (o3 < 0 and o4 > 0))


# ---------------------------------------------------------------- symmetries
# The 8 symmetries of the unit square as maps on points, and how they permute the
# sides (label order top=0, right=1, bottom=2, left=3).
def _mk():
    ts = []
    # rotation by k*90 deg counterclockwise about (1/2,1/2), optionally after a
    # reflection x -> 1-x.
    for refl in (0, 1):
        for k in range(4):
            ts.append((refl, k))
    return ts


TRANSFORMS = _mk()  # index t = refl*4 + k


def apply_transform(t, p):
    refl, k = TRANSFORMS[t]
    x, y = p
    if refl:
        x = 1 - x
    for _ in range(k):  # rotate ccw by 90 about centre: (x,y) -> (1-y, x)
        x, y = 1 - y, x
    return (x, y)


# side direction vectors (outward normals) in label order
_NORMALS = [(0, 1), (1, 0), (0, -1), (-1, 0)]


def transform_side(t, s):
    """Index of the side that canonical side s becomes under transform t."""
    refl, k = TRANSFORMS[t]
    nx, ny = _NORMALS[s]
    if refl:
        nx = -nx
    for _ in range(k):
        nx, ny = -ny, nx
    return _NORMALS.index((nx, ny))


def transform_labels(t, labels):
    out = [None] * 4
    for s in range(4):
        out[transform_side(t, s)] = labels[s]
    return "".join(out)


def canonical_of(labels):
    """(canonical pattern, transform t) with transform_labels(t, canonical) == labels."""
    for c in CANONICAL:
        for t in range(8):
            if transform_labels(t, c) == labels:
                return c, t
    return None, None


# ---------------------------------------------------------------- exact tile check
def check_tile(labels, interior, tris, verbose=False, bpts=None):
    """Exact check of one tile.  interior: list of Fraction points; tris: index triples
    into boundary+interior.  bpts: another boundary polygon (counterclockwise, exact;
    labels then only names it and no key is checked), e.g. the point block's.  Returns
    dict of exact results; raises AssertionError on failure."""
    if bpts is None:
        bpts, keys = boundary(labels)
    else:
        keys = []
    pts = bpts + list(interior)
    nb = len(bpts)
    errs = []
    # 1. corners undeformed and boundary vertices as prescribed (by construction); the
    # boundary polygon is simple and counterclockwise.
    for i, k in enumerate(keys):
        if k % 12 == 0:
            c = [(0, 0), (1, 0), (1, 1), (0, 1)][k // 12]
            if pts[i] != (c[0], c[1]):
                errs.append("corner %d moved" % k)
    parea = polygon_area2(bpts)
    # 2. interior points strictly inside the polygon (winding test, exact)
    for j, p in enumerate(interior):
        if not point_in_polygon_strict(p, bpts):
            errs.append("interior point %d not strictly inside" % j)
    # 3. triangles: positive orientation, quality
    worst_a2 = F(0)
    minang, maxang = 180.0, 0.0
    tarea = F(0)
    for (i, j, k) in tris:
        a, b, c = pts[i], pts[j], pts[k]
        ar = orient(a, b, c)
        if ar <= 0:
            errs.append("triangle %s not counterclockwise" % ((i, j, k),))
            continue
        tarea += ar
        if not aspect_le(a, b, c, ASPECT_MAX):
            errs.append("triangle %s aspect > 5/3" % ((i, j, k),))
        worst_a2 = max(worst_a2, aspect2(a, b, c))
        for o, u, v in ((a, b, c), (b, c, a), (c, a, b)):
            if not angle_ge_atan34(o, u, v):
                errs.append("triangle %s angle < atan(3/4)" % ((i, j, k),))
            if not angle_lt_80(o, u, v):
                errs.append("triangle %s angle >= 80" % ((i, j, k),))
        import math
        for o, u, v in ((a, b, c), (b, c, a), (c, a, b)):
            uu, vv = sub(u, o), sub(v, o)
            ang = math.degrees(math.atan2(abs(float(cross(uu, vv))), float(dot(uu, vv))))
            minang = min(minang, ang)
            maxang = max(maxang, ang)
    # 4. exact tiling: areas sum to polygon area
    if tarea != parea:
        errs.append("area sum %s != polygon area %s" % (tarea / 2, parea / 2))
    # 5. conforming: no vertex in the interior of any triangle edge or triangle
    edges = {}
    for (i, j, k) in tris:
        for (u, v) in ((i, j), (j, k), (k, i)):
            if (u, v) in edges:
                errs.append("directed edge %s used twice" % ((u, v),))
            edges[(u, v)] = True
    for (u, v) in edges:
        for m, p in enumerate(pts):
            if m != u and m != v and on_segment_interior(p, pts[u], pts[v]):
                errs.append("vertex %d on edge %s" % (m, (u, v)))
    for (i, j, k) in tris:
        for m, p in enumerate(pts):
            if m not in (i, j, k) and point_in_triangle_strict(p, pts[i], pts[j], pts[k]):
                errs.append("vertex %d inside triangle %s" % (m, (i, j, k)))
    # every directed edge is either a boundary edge (ccw) or has its twin
    bedges = set((i, (i + 1) % nb) for i in range(nb))
    for (u, v) in edges:
        if (u, v) in bedges:
            continue
        if (v, u) not in edges:
            errs.append("edge %s has no twin and is not a boundary edge" % ((u, v),))
    for e in bedges:
        if e not in edges:
            errs.append("boundary edge %s not covered" % (e,))
    used = set(x for t in tris for x in t)
    for m in range(len(pts)):
        if m not in used:
            errs.append("vertex %d unused" % m)
    # Euler: T = B + 2I - 2
    if len(tris) != nb + 2 * len(interior) - 2:
        errs.append("triangle count %d != B+2I-2" % len(tris))
    if errs:
        raise AssertionError("%s: %s" % (labels, "; ".join(errs[:10])))
    return {"worst_aspect2": worst_a2, "min_angle": minang, "max_angle": maxang,
            "ntris": len(tris)}


def point_in_polygon_strict(p, poly):
    """Exact: p strictly inside simple polygon poly (not on its boundary)."""
    n = len(poly)
    for i in range(n):
        if on_segment_interior(p, poly[i], poly[(i + 1) % n]) or p == poly[i]:
            return False
    wn = 0
    for i in range(n):
        a, b = poly[i], poly[(i + 1) % n]
        if a[1] <= p[1]:
            if b[1] > p[1] and orient(a, b, p) > 0:
                wn += 1
        else:
            if b[1] <= p[1] and orient(a, b, p) < 0:
                wn -= 1
    return wn != 0
