#!/usr/bin/env python3
"""Acute tiles for Theorem 4 (Bern-Eppstein-Gilbert 1994, Sec. 4, Lemmas 4-5, Fig. 5a).

  python3 tools/tilegen/acute_tiles.py --check   exact re-check of the stored tiles
                                                 (tools/tilegen/acute_tiles.json) and of
                                                 the generated files being up to date
  python3 tools/tilegen/acute_tiles.py --write   regenerate src/construct/theorem4_tiles.c,
                                                 docs/tiles/*.svg, docs/acute-tiles.md
  /usr/bin/python3 tools/tilegen/acute_tiles.py --search [--patterns aaaa,bbbb]
                   [--seconds 90] [--seed 11]    re-run the design search (needs numpy
                                                 and scipy) and store the result in the
                                                 json file (then run --write)

--check and --write use only the standard library and exact rational arithmetic.
"""
import argparse
import json
import math
import os
import sys
from fractions import Fraction as F

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, HERE)
import tilecommon as tc  # noqa: E402

DATA = os.path.join(HERE, "acute_tiles.json")
C_OUT = os.path.join(ROOT, "src", "construct", "theorem4_tiles.c")
DOC_OUT = os.path.join(ROOT, "docs", "acute-tiles.md")
SVG_DIR = os.path.join(ROOT, "docs", "tiles")
# The box that carries an input point uses a separate "point tile" (json: point_tile): a
# tile for one of the patterns (bbbb) whose centre vertex may move in a large square.


def frac(s):
    return F(s)


def load():
    with open(DATA) as f:
        d = json.load(f)
    tiles = {}
    for p in tc.CANONICAL:
        t = d["tiles"][p]
        tiles[p] = {
            "interior": [(frac(x), frac(y)) for x, y in t["interior"]],
            "tris": [tuple(x) for x in t["tris"]],
            "search": t.get("search", {}),
        }
    pt = d["point_tile"]
    tiles["point"] = {
        "pattern": pt["pattern"], "vertex": pt["vertex"],
        "interior": [(frac(x), frac(y)) for x, y in pt["interior"]],
        "tris": [tuple(x) for x in pt["tris"]],
        "search": pt.get("search", {}),
    }
    return d, tiles


def save(d):
    with open(DATA, "w") as f:
        json.dump(d, f, indent=1, sort_keys=True)
        f.write("\n")


# ---------------------------------------------------------------- movable vertex
def delta_ok(pts, tris, v, delta):
    """Exact: every triangle incident to vertex v keeps aspect <= 5/3 (and positive
    orientation) when v moves to any corner of the square of half-side delta around its
    position.  The set of positions of v for which one triangle (v,p,q) satisfies
    longest^2 <= (5/3) * 2*area is convex (half-plane for side pq, a disk for each of
    the sides vp, vq), so this corner test covers the whole square."""
    x0, y0 = pts[v]
    inc = [t for t in tris if v in t]
    for dx in (-delta, delta):
        for dy in (-delta, delta):
            q = list(pts)
            q[v] = (x0 + dx, y0 + dy)
            for (i, j, k) in inc:
                if not tc.aspect_le(q[i], q[j], q[k], tc.ASPECT_MAX):
                    return False
    return True


def max_delta(pts, tris, v, den=1000):
    """Largest delta = m/den (m integer) with delta_ok; 0 if none."""
    lo, hi = 0, den // 4
    if not delta_ok(pts, tris, v, F(0)):
        return F(-1)
    while lo < hi:
        mid = (lo + hi + 1) // 2
        if delta_ok(pts, tris, v, F(mid, den)):
            lo = mid
        else:
            hi = mid - 1
    return F(lo, den)


def incident_worst(pts, tris, v):
    return max(tc.aspect2(pts[i], pts[j], pts[k]) for (i, j, k) in tris if v in (i, j, k))


def analyse(tiles):
    out = {}
    for p in tc.CANONICAL + ["point"]:
        t = tiles[p]
        lab = t.get("pattern", p)
        res = tc.check_tile(lab, t["interior"], t["tris"])
        bpts, keys = tc.boundary(lab)
        pts = bpts + t["interior"]
        nb = len(bpts)
        deltas = [max_delta(pts, t["tris"], nb + j) for j in range(len(t["interior"]))]
        worst_tri = max(t["tris"], key=lambda tr: tc.aspect2(pts[tr[0]], pts[tr[1]], pts[tr[2]]))
        out[p] = dict(res, bpts=bpts, keys=keys, pts=pts, nb=nb, deltas=deltas,
                      worst_tri=worst_tri,
                      inc_worst=[incident_worst(pts, t["tris"], nb + j)
                                 for j in range(len(t["interior"]))])
    return out


def point_delta(tiles, an):
    t, a = tiles["point"], an["point"]
    return a["deltas"][t["vertex"] - a["nb"]]


# ---------------------------------------------------------------- C generation
def common_den(pts):
    d = 1
    for x, y in pts:
        d = d * x.denominator // math.gcd(d, x.denominator)
        d = d * y.denominator // math.gcd(d, y.denominator)
    return d


def sqrt_str(f):
    return "%.6f" % math.sqrt(float(f))


C_ACCESSOR = r'''
/* ---- accessor (hand-written part of the generator's template) ---------------- */

static int label_code(char c)
{
    return c == 'a' ? 0 : c == 'b' ? 1 : c == 'c' ? 2 : -1;
}

/* Side index (label order: 0 top, 1 right, 2 bottom, 3 left) that canonical side s
 * becomes under transform t = refl*4 + k: first x -> 1-x if refl, then k
 * counterclockwise quarter turns about the box centre. */
static int transform_side(int t, int s)
{
    int refl = t / 4, k = t % 4;
    if (refl && (s == 1 || s == 3))
        s = 4 - s; /* x -> 1-x swaps left and right */
    /* a counterclockwise quarter turn maps top->left, right->top, bottom->right,
     * left->bottom: s -> (s + 3) mod 4 */
    return (s + 3 * k) % 4;
}

int qtm_theorem4_tile_find(const char labels[4], int *pattern, int *transform)
{
    for (int i = 0; i < 4; i++)
        if (label_code(labels[i]) < 0)
            return -1;
    for (int p = 0; p < QTM_THEOREM4_NPATTERNS; p++)
        for (int t = 0; t < 8; t++) {
            int ok = 1;
            for (int s = 0; s < 4 && ok; s++)
                ok = labels[transform_side(t, s)] == qtm_theorem4_tiles[p].pattern[s];
            if (ok) {
                *pattern = p;
                *transform = t;
                return 0;
            }
        }
    return -1;
}

/* Places canonical tile c (table index p) under transform t into *out. */
static int place(const qtm_theorem4_tile *c, int p, int t, qtm_theorem4_tile_inst *out)
{
    const int den = c->den, refl = t / 4, k = t % 4;
    int nv = c->nb + c->ni, map[QTM_THEOREM4_MAX_VERTS];
    int num[QTM_THEOREM4_MAX_VERTS][2], key[QTM_THEOREM4_MAX_VERTS];
    for (int i = 0; i < nv; i++) {
        long x = c->num[i][0], y = c->num[i][1];
        if (refl)
            x = den - x;
        for (int r = 0; r < k; r++) { /* (x,y) -> (1-y, x) */
            long tx = den - y;
            y = x;
            x = tx;
        }
        num[i][0] = (int)x;
        num[i][1] = (int)y;
        if (i < c->nb) {
            int kk = refl ? (12 - c->key[i] + 48) % 48 : c->key[i];
            key[i] = (kk + 12 * k) % 48;
        } else {
            key[i] = -1;
        }
    }
    /* new order: boundary vertices by increasing key (counterclockwise from (0,0)),
     * then the interior vertices in table order */
    int pos = 0;
    for (int kk = 0; kk < 48; kk++)
        for (int i = 0; i < c->nb; i++)
            if (key[i] == kk)
                map[i] = pos++;
    for (int i = c->nb; i < nv; i++)
        map[i] = i;
    if (pos != c->nb)
        return -1; /* cannot happen for the generated table */
    out->pattern = p;
    out->transform = t;
    out->nb = c->nb;
    out->nv = nv;
    out->nt = c->nt;
    out->den = den;
    out->point_vertex = -1;
    for (int i = 0; i < nv; i++) {
        int m = map[i];
        out->num[m][0] = num[i][0];
        out->num[m][1] = num[i][1];
        out->v[m][0] = (double)num[i][0] / (double)den;
        out->v[m][1] = (double)num[i][1] / (double)den;
        out->key[m] = key[i];
        out->delta[m] = i >= c->nb ? c->delta[i - c->nb] : 0.0;
        if (i == c->point_vertex)
            out->point_vertex = m;
    }
    for (int j = 0; j < c->nt; j++) {
        int a = map[c->tri[j][0]], b = map[c->tri[j][1]], d = map[c->tri[j][2]];
        out->tri[j][0] = a;
        out->tri[j][1] = refl ? d : b; /* a reflection reverses orientation */
        out->tri[j][2] = refl ? b : d;
    }
    return 0;
}

int qtm_theorem4_tile_get(const char labels[4], qtm_theorem4_tile_inst *out)
{
    int p, t;
    if (!labels || !out || qtm_theorem4_tile_find(labels, &p, &t) != 0)
        return -1;
    return place(&qtm_theorem4_tiles[p], p, t, out);
}

int qtm_theorem4_point_tile_get(qtm_theorem4_tile_inst *out)
{
    if (!out)
        return -1;
    for (int p = 0; p < QTM_THEOREM4_NPATTERNS; p++)
        if (qtm_theorem4_tiles[p].pattern[0] == qtm_theorem4_point_tile.pattern[0] &&
            qtm_theorem4_tiles[p].pattern[1] == qtm_theorem4_point_tile.pattern[1] &&
            qtm_theorem4_tiles[p].pattern[2] == qtm_theorem4_point_tile.pattern[2] &&
            qtm_theorem4_tiles[p].pattern[3] == qtm_theorem4_point_tile.pattern[3])
            return place(&qtm_theorem4_point_tile, p, 0, out);
    return -1;
}
'''


def gen_tile_init(w, name, lab, t, a, pv, indent="    "):
    pts = a["pts"]
    den = common_den(pts)
    w(indent + "/* %s: %d boundary + %d interior vertices, %d triangles;" %
      (name, a["nb"], len(t["interior"]), len(t["tris"])))
    w(indent + " * worst aspect %s (exact: sqrt(%s)), angles %.4f..%.4f deg */" %
      (sqrt_str(a["worst_aspect2"]), a["worst_aspect2"], a["min_angle"], a["max_angle"]))
    w(indent + "{\"%s\", %d, %d, %d, %d," % (lab, a["nb"], len(t["interior"]), len(t["tris"]), den))
    w(indent + " /* vertex coordinates * den (exact) */")
    w(indent + " {")
    for i, (x, y) in enumerate(pts):
        kind = "boundary key %d" % a["keys"][i] if i < a["nb"] else "interior"
        w(indent + "  {%d, %d}, /* %d: (%s, %s) %s */" % (int(x * den), int(y * den), i, x, y, kind))
    w(indent + " },")
    w(indent + " /* boundary keys: perimeter position ccw from (0,0) in 1/12 of a side */")
    w(indent + " {" + ", ".join(str(k) for k in a["keys"]) + "},")
    w(indent + " /* triangles, counterclockwise */")
    w(indent + " {" + ", ".join("{%d, %d, %d}" % tr for tr in t["tris"]) + "},")
    w(indent + " /* delta per interior vertex: half-side (box units) of the square in which it")
    w(indent + "  * may move with every incident triangle keeping aspect <= 5/3 (exact) */")
    w(indent + " {" + ", ".join("%s" % ("%.3f" % float(d) if d >= 0 else "0.0") for d in a["deltas"]) + "},")
    w(indent + " %d, %.6f, %.6f, %.6f}" % (pv, math.sqrt(float(a["worst_aspect2"])),
                                            a["min_angle"], a["max_angle"]))


def gen_c(tiles, an):
    keys = tc.CANONICAL + ["point"]
    maxv = max(an[p]["nb"] + len(tiles[p]["interior"]) for p in keys)
    maxt = max(len(tiles[p]["tris"]) for p in keys)
    maxi = max(len(tiles[p]["interior"]) for p in keys)
    L = []
    w = L.append
    w("/* GENERATED by tools/tilegen/acute_tiles.py --write from tools/tilegen/acute_tiles.json.")
    w(" * Do not edit: change the generator or the data and regenerate; re-check with")
    w(" * python3 tools/tilegen/acute_tiles.py --check.  See docs/acute-tiles.md.")
    w(" *")
    w(" * Acute tiles of Theorem 4 (Bern-Eppstein-Gilbert 1994, Sec. 4, Lemma 5): for each of")
    w(" * the nine canonical label patterns, the deformed unit box, interior Steiner points")
    w(" * and a triangulation in which every triangle has aspect ratio <= 5/3 and all angles")
    w(" * in [atan(3/4) = 36.87, 80) degrees, verified exactly with rational arithmetic;")
    w(" * plus the point tile (a bbbb tile whose centre vertex carries an input point). */")
    w('#include "theorem4_tiles.h"')
    w("")
    w("#include <stddef.h>")
    w("")
    w("#if QTM_THEOREM4_MAX_VERTS < %d || QTM_THEOREM4_MAX_TRIS < %d || QTM_THEOREM4_MAX_INTERIOR < %d"
      % (maxv, maxt, maxi))
    w("#error acute_tiles.h limits too small for the generated table")
    w("#endif")
    w("")
    w("const qtm_theorem4_tile qtm_theorem4_tiles[QTM_THEOREM4_NPATTERNS] = {")
    for p in tc.CANONICAL:
        gen_tile_init(w, p, p, tiles[p], an[p], -1)
        L[-1] += ","
    w("};")
    w("")
    t = tiles["point"]
    w("const qtm_theorem4_tile qtm_theorem4_point_tile =")
    gen_tile_init(w, "point tile (%s, input point at vertex %d, delta %s)" % (t["pattern"], t["vertex"], point_delta(tiles, an)),
                  t["pattern"], t, an["point"], t["vertex"], indent="")
    L[-1] += ";"
    w(C_ACCESSOR)
    return "\n".join(L)


# ---------------------------------------------------------------- SVG
def gen_svg(p, t, a, mark=None):
    S, M = 400, 40
    pts = a["pts"]

    def X(q):
        return M + float(q[0]) * S

    def Y(q):
        return M + (1 - float(q[1])) * S
    L = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" viewBox="0 0 %d %d">'
         % (S + 2 * M, S + 2 * M + 30, S + 2 * M, S + 2 * M + 30),
         '<rect x="%d" y="%d" width="%d" height="%d" fill="none" stroke="#bbb" '
         'stroke-dasharray="4 4"/>' % (M, M, S, S)]
    worst = a["worst_aspect2"]
    for (i, j, k) in t["tris"]:
        asp2 = tc.aspect2(pts[i], pts[j], pts[k])
        # colour: green (equilateral) .. red (5/3)
        s = (math.sqrt(float(asp2)) - 2 / math.sqrt(3)) / (5 / 3 - 2 / math.sqrt(3))
        s = max(0.0, min(1.0, s))
        col = "#%02x%02x%02x" % (int(120 + 135 * s), int(220 - 120 * s), 120)
        L.append('<polygon points="%s" fill="%s" stroke="#222" stroke-width="1.2"/>' % (
            " ".join("%.2f,%.2f" % (X(pts[m]), Y(pts[m])) for m in (i, j, k)), col))
    if mark is not None:
        v, dl = mark
        L.append('<rect x="%.2f" y="%.2f" width="%.2f" height="%.2f" fill="none" stroke="#000" '
                 'stroke-width="1"/>' % (X(pts[v]) - float(dl) * S, Y(pts[v]) - float(dl) * S,
                                         2 * float(dl) * S, 2 * float(dl) * S))
    for m, q in enumerate(pts):
        fill = "#000" if m < a["nb"] else "#1f4fd0"
        L.append('<circle cx="%.2f" cy="%.2f" r="3.5" fill="%s"/>' % (X(q), Y(q), fill))
    L.append('<text x="%d" y="%d" font-family="sans-serif" font-size="13">%s: worst aspect %s, '
             'angles %.2f-%.2f deg</text>' % (M, S + 2 * M + 15, p, sqrt_str(worst),
                                             a["min_angle"], a["max_angle"]))
    L.append("</svg>")
    return "\n".join(L) + "\n"


# ---------------------------------------------------------------- docs
def gen_doc(d, tiles, an):
    tp, a0 = tiles["point"], an["point"]
    pv = tp["vertex"] - a0["nb"]
    pvpt = tp["interior"][pv]
    L = []
    w = L.append
    w("# Acute tiles (Theorem 4)")
    w("")
    w("<!-- GENERATED by tools/tilegen/acute_tiles.py --write; edit the generator, not this file. -->")
    w("")
    w("Bern, Eppstein and Gilbert (1994), Section 4, triangulate every box of a *strongly")
    w("balanced* quadtree (orthogonal and diagonal neighbours within a factor 2) with a tile")
    w("chosen by the labels of its four sides, and claim (Lemma 5) aspect ratio <= 5/3 for")
    w("every triangle; the tiles (Fig. 5a) are not in the text.  The tiles below were designed")
    w("by a search program and **every triangle of every tile is checked exactly** with")
    w("rational arithmetic.  All nine patterns reach the bound.")
    w("")
    w("## Conventions")
    w("")
    w("* Unit box [0,1]^2.  Labels are written clockwise from the top: `labels[0]` top,")
    w("  `labels[1]` right, `labels[2]` bottom, `labels[3]` left.  `a`: the neighbour across")
    w("  the side is split (two half-size boxes); `b`: same-size neighbour; `c`: larger")
    w("  neighbour.  Lemma 4: up to the 8 symmetries of the square only `aaaa abbb aabb abab")
    w("  aaab abcb bbbb bbcc bbbc` occur.")
    w("* Deformed sides (box side l = 1): `c`: two equal segments, the midpoint moved out of")
    w("  the box by 1/6.  `a`: four equal segments, the points at 1/4 and 3/4 moved into the")
    w("  box by 1/12 (exactly the `c` deformation of the half-size neighbours), the midpoint")
    w("  (a corner of the small neighbours) stays.  `b`: three equal straight segments.")
    w("  Box corners never move.  So the vertices on a side depend only on that side's label,")
    w("  and two tiles sharing a side match (a `b` meets a `b`; an `a` side of length l")
    w("  meets two `c` sides of length l/2).")
    w("* Boundary vertices are listed counterclockwise from the corner (0,0).  Each carries a")
    w("  *perimeter key*: its position along the undeformed boundary, counterclockwise from")
    w("  (0,0), in units of 1/12 of a side (corners 0, 12, 24, 36).  The key is the exact name")
    w("  of a boundary vertex; use it, not floating-point coordinates, to glue tiles.")
    w("")
    w("## Exact tests (tools/tilegen/tilecommon.py)")
    w("")
    w("For every triangle (a,b,c), with exact `Fraction` coordinates:")
    w("")
    w("* orientation: `orient(a,b,c) > 0` (counterclockwise, non-degenerate);")
    w("* aspect ratio (longest side / altitude onto it = longest^2 / (2 area)) <= 5/3:")
    w("  `longest^2 <= (5/3) * orient(a,b,c)`;")
    w("* every angle >= atan(3/4) = 36.8699 deg: at vertex o with edge vectors u, v:")
    w("  `dot(u,v) <= 0 or 4 |cross(u,v)| >= 3 dot(u,v)` (tan(angle) >= 3/4);")
    w("* every angle < 80 deg: `dot(u,v) > 0 and dot^2 >= r^2 |u|^2 |v|^2` with the rational")
    w("  r = 0.17365 > cos 80 deg = 0.173648..., i.e. cos(angle) >= r > cos 80.")
    w("")
    w("(Both angle bounds in fact follow from aspect <= 5/3: a triangle with aspect A has")
    w("smallest angle t with sin t >= 1/A = 3/5, i.e. t >= atan(3/4), and largest angle at")
    w("most 2 atan(A/2) = 2 atan(5/6) = 79.61 deg; they are tested separately anyway.)")
    w("")
    w("For every tile: corners undeformed, interior points strictly inside the deformed")
    w("polygon, the triangle areas sum exactly to the polygon's area, every directed edge is")
    w("used once and every interior edge has its twin, every boundary edge is covered, no")
    w("vertex lies inside a triangle or in the interior of an edge (conforming), every")
    w("vertex is used, and #triangles = B + 2I - 2.")
    w("Also checked exactly: each tile's 8 images under the symmetries of the square are")
    w("valid tiles for the transformed labels, and sides glue: a `b` side equals the `b` side")
    w("of the same-size neighbour, an `a` side equals the two `c` sides of the half-size")
    w("neighbours (vertex sets, exact).")
    w("")
    w("## The tiles")
    w("")
    w("| pattern | boundary | interior | triangles | worst aspect | min angle | max angle | grid D |")
    w("|---|---|---|---|---|---|---|---|")
    for p in tc.CANONICAL:
        a, t = an[p], tiles[p]
        w("| `%s` | %d | %d | %d | %s | %.2f | %.2f | 1/%s |" % (
            p, a["nb"], len(t["interior"]), len(t["tris"]), sqrt_str(a["worst_aspect2"]),
            a["min_angle"], a["max_angle"], t["search"].get("D", "?")))
    w("")
    w("Worst aspect ratios are exact values rounded to 6 digits (the exact value is the")
    w("square root of the rational recorded in `src/construct/theorem4_tiles.c`); angles are in")
    w("degrees.  Overall: worst aspect %s < 5/3 = 1.666667, smallest angle %.2f deg, largest"
      % (sqrt_str(max(an[p]["worst_aspect2"] for p in tc.CANONICAL)),
         min(an[p]["min_angle"] for p in tc.CANONICAL)))
    w("angle %.2f deg." % max(an[p]["max_angle"] for p in tc.CANONICAL))
    w("")
    for p in tc.CANONICAL:
        a, t = an[p], tiles[p]
        w("### `%s`" % p)
        w("")
        w("![%s](tiles/%s.svg)" % (p, p))
        w("")
        w("Interior points: " + ", ".join("(%s, %s)" % q for q in t["interior"]) + ".")
        w("Worst triangle %s, aspect %s; float optimum of the search %.6f." % (
            a["worst_tri"], sqrt_str(a["worst_aspect2"]), t["search"].get("float_aspect", float("nan"))))
        w("")
    w("## The tile that carries an input point")
    w("")
    w("Theorem 4's proof puts each input point at an interior vertex of a tile whose incident")
    w("triangles stay within the bound when that vertex moves in a small neighbourhood; the")
    w("paper uses the centre of the `aaaa` tile (incident aspect 8/5).  We use a separate")
    w("**point tile** (`qtm_theorem4_point_tile`, `qtm_theorem4_point_tile_get`) for the pattern")
    w("`%s`, designed for a large movable square around its centre vertex: structured" % tp["pattern"])
    w("seeds with a centre vertex, the search's triangulation step, then")
    w("`tools/tilegen/point_tile_opt.py` maximises delta (incident triangles <= 1.655 at the")
    w("square's corners, all others <= 1.64) and the result is snapped to 1/%s." % tp["search"].get("D", "?"))
    w("Why `bbbb` and not `aaaa`: (1) a larger delta: %s here, against 0.038 for the best" % a0["deltas"][pv])
    w("`aaaa` variant we found (the `aaaa` triangulation re-optimised the same way) and %s"
      % an["aaaa"]["deltas"][-1])
    w("for the centre of the ordinary `aaaa` tile; (2) the point's box then only needs four")
    w("same-size neighbours, which is what a uniform (shifted) block of boxes gives, while")
    w("`aaaa` needs all four neighbours split.  The ordinary tiles are not affected.")
    w("")
    w("![point tile](tiles/point.svg)")
    w("")
    w("Interior points: " + ", ".join("(%s, %s)" % q for q in tp["interior"]) + ".")
    w("")
    w("The point vertex is vertex %d (`point_vertex`), at (%s, %s), of degree %d.  At rest the"
      % ((tp["vertex"],) + tuple(pvpt) + (sum(1 for t in tp["tris"] if tp["vertex"] in t),)))
    w("tile's worst aspect is %s (angles %.2f..%.2f deg) and its incident triangles' worst is %s."
      % (sqrt_str(a0["worst_aspect2"]), a0["min_angle"], a0["max_angle"], sqrt_str(a0["inc_worst"][pv])))
    w("**delta = %s** (= %.3f): the vertex may move anywhere in the closed square of"
      % (a0["deltas"][pv], float(a0["deltas"][pv])))
    w("half-side delta (in units of the box side) around (%s, %s), and every incident" % tuple(pvpt))
    w("triangle keeps aspect <= 5/3 (hence angles in [36.87, 79.61] deg) and positive")
    w("orientation, so the tile stays a valid triangulation with all bounds of Theorem 4.")
    w("")
    w("Why checking the 4 corners of the square is a proof: for one triangle (v,p,q) with p, q")
    w("fixed, the condition is `|e|^2 <= (5/3) * orient(v,p,q)` for its three sides e.")
    w("orient is affine in v; for e = pq the condition is a half-plane, for e = vp (or vq) it")
    w("is `|v-p|^2 - (5/3) orient(v,p,q) <= 0`, a quadratic with Hessian 2I: a disk.  So the")
    w("set of good positions is an intersection of half-planes and disks, convex, and a square")
    w("lies in a convex set iff its corners do.  delta is the largest multiple of 1/1000 whose")
    w("4 corners pass the exact test (`max_delta` in acute_tiles.py).  The other triangles of")
    w("the tile do not move.")
    w("")
    w("delta of every interior vertex of every tile (largest multiple of 1/1000; 0 means the")
    w("vertex must stay put), for a mesher that prefers another tile:")
    w("")
    w("| pattern | vertex: delta |")
    w("|---|---|")
    for p in tc.CANONICAL:
        a = an[p]
        w("| `%s` | %s |" % (p, ", ".join("%d: %s" % (a["nb"] + j, dd)
                                          for j, dd in enumerate(a["deltas"]))))
    w("")
    w("## C interface (src/construct/theorem4_tiles.h)")
    w("")
    w("`qtm_theorem4_tiles[9]` is the canonical table (exact coordinates as integers over a")
    w("common denominator, perimeter keys, triangles, deltas).  `qtm_theorem4_tile_get(labels,")
    w("&inst)` takes the four labels clockwise from the top, finds the canonical pattern and")
    w("the symmetry t (0..7: reflect x -> 1-x if t >= 4, then t mod 4 counterclockwise quarter")
    w("turns about the centre), and returns the transformed tile in unit-box coordinates:")
    w("boundary vertices again counterclockwise from (0,0) with their perimeter keys, interior")
    w("vertices after them, triangles counterclockwise (a reflection swaps two indices), the")
    w("exact coordinates `num/den`, and per-vertex `delta`.  `qtm_theorem4_point_tile_get(&inst)`")
    w("returns the point tile (`point_vertex` set; it is -1 in all other instances).")
    w("`tests/test_acute_tiles.c` re-checks, in floating point, all 72 symmetric images of the")
    w("nine tiles (transformed by the test's own code), the 28 valid label strings through the")
    w("accessor (and that the 53 invalid ones are refused), and the point tile, also with its")
    w("point vertex moved over a 41 x 41 grid of the delta square: angles, aspect, area sums,")
    w("conformity, and that each side carries exactly the vertices its label prescribes.")
    w("")
    w("## How the tiles were found (tools/tilegen/acute_search.py)")
    w("")
    w("1. *Seed.*  Interior points from a structured family: for each side, one point at the")
    w("   side's middle (or two, at 1/4 and 3/4) at a random depth 0.15-0.35 inside; optionally")
    w("   one point on each corner's diagonal at distance 0.2-0.35; optionally the centre;")
    w("   small random jitter.  (Plain random starts and 'equilateral apex' seeds were tried")
    w("   first and get stuck at aspect 2: a fixed boundary ear such as the 90-degree `bb`")
    w("   corner triangle cannot be improved by moving interior points.)")
    w("2. *Best triangulation of the points.*  Branch and bound over all empty triangles")
    w("   inside the polygon (aspect <= 4; all-boundary triangles above 5/3 heavily")
    w("   penalised): an advancing front from the boundary, each open directed edge covered")
    w("   by exactly one triangle on its left, most-constrained edge first, crossing edges")
    w("   blocked; minimises the maximum aspect ratio.")
    w("3. *Move the points* for that triangulation: min t subject to `|e|^2 <= t * 2 area`")
    w("   for every side e of every triangle (epigraph of the max aspect; scipy SLSQP).")
    w("4. Repeat 2-3 until the triangulation no longer changes; random restarts for %s s per"
      % d.get("search_seconds", "90"))
    w("   pattern; keep the best (fewest points on ties).")
    w("5. *Snap* to the grid 1/D, D in 12, 24, 36, ... 240, with a lattice descent (moves of")
    w("   1/D that lower the exact worst aspect), and keep the first D whose exact worst")
    w("   aspect is <= 5/3 and within 0.02 of the float optimum; then the full exact check.")
    w("")
    w("The search is randomised and time-limited, so it is a design tool; the stored result")
    w("(`tools/tilegen/acute_tiles.json`) is the source of truth, and the exact check is what")
    w("certifies it.")
    w("")
    w("Regenerate / re-check:")
    w("")
    w("```")
    w("/usr/bin/python3 tools/tilegen/acute_tiles.py --search   # optional; needs numpy+scipy")
    w("python3 tools/tilegen/acute_tiles.py --write    # acute_tiles.c, docs/tiles/*.svg, this file")
    w("python3 tools/tilegen/acute_tiles.py --check    # exact check + generated files up to date")
    w("```")
    w("")
    w("## Notes for the mesher")
    w("")
    w("* The tiles assume the strongly balanced tree and the labels exactly as above; a box")
    w("  with an `a` next to a `c`, or two opposite `c`s, has no tile (`qtm_theorem4_tile_get`")
    w("  returns -1).")
    w("* A triangle of aspect exactly 5/3 does not occur (worst %s in the nine tiles, %s in"
      % (sqrt_str(max(an[p]["worst_aspect2"] for p in tc.CANONICAL)), sqrt_str(an["point"]["worst_aspect2"])))
    w("  the point tile at rest), so floating-point coordinates `x0 + l * num/den` keep the")
    w("  bound with a wide margin; only the moved point vertex can approach 5/3.")
    w("* To place an input point, grid shifting (as in Sec. 3.1, see docs/nonobtuse.md) must")
    w("  make the point's box a `%s` box (four same-size neighbours) of side l whose centre" % tp["pattern"])
    w("  is within delta * l = %.3f l of the point in both coordinates; triangulate that box"
      % float(a0["deltas"][pv]))
    w("  with the point tile and replace its point vertex by the input point.  With a grid")
    w("  of cells of side h around the point, the nearest cell corner is within h/2 per axis,")
    w("  so l >= h / (2 delta), i.e. l = 16 h suffices (h/(2*16h) = 0.031 <= delta).")
    w("* The mesher does both: grid shifting with this point tile (docs/theorem4.md, Sec. 3,")
    w("  now only for the tests) and, by default, the *point block*: a 2x2 block of boxes")
    w("  with `b` sides all round, triangulated by one of 50 variants whose point vertex may")
    w("  be anywhere within l/2 of the block centre (no grid shifting at all;")
    w("  tools/tilegen/point_block.py, docs/theorem4.md, Sec. 2).")
    return "\n".join(L) + "\n"


# ---------------------------------------------------------------- main
def outputs(d, tiles, an):
    files = {C_OUT: gen_c(tiles, an) + "\n", DOC_OUT: gen_doc(d, tiles, an)}
    for p in tc.CANONICAL:
        files[os.path.join(SVG_DIR, p + ".svg")] = gen_svg(p, tiles[p], an[p])
    tp = tiles["point"]
    files[os.path.join(SVG_DIR, "point.svg")] = gen_svg(
        "point tile (%s)" % tp["pattern"], tp, an["point"], mark=(tp["vertex"], an["point"]["deltas"][tp["vertex"] - an["point"]["nb"]]))
    return files


def report(an):
    for p in tc.CANONICAL + ["point"]:
        a = an[p]
        print("%s: %2d triangles, worst aspect %s (exact %s), angles %.4f..%.4f deg, deltas %s" % (
            p, a["ntris"], sqrt_str(a["worst_aspect2"]), a["worst_aspect2"], a["min_angle"],
            a["max_angle"], [str(x) for x in a["deltas"]]))


def check_symmetries(tiles):
    """Every one of the 8 symmetries of every tile is again a valid tile for the
    transformed labels (exact)."""
    for name in tc.CANONICAL + ["point"]:
        t = tiles[name]
        p = t.get("pattern", name)
        bpts, keys = tc.boundary(p)
        pts = bpts + t["interior"]
        for s in range(8):
            lab = tc.transform_labels(s, p)
            nb2, keys2 = tc.boundary(lab)
            q = [tc.apply_transform(s, x) for x in pts]
            # the transformed boundary points must be exactly the boundary of lab
            pos = {}
            for i in range(len(bpts)):
                assert q[i] in nb2, (p, s, i)
                pos[i] = nb2.index(q[i])
            m = [pos[i] if i < len(bpts) else len(nb2) + i - len(bpts) for i in range(len(pts))]
            refl = tc.TRANSFORMS[s][0]
            tr = [(m[a], m[c], m[b]) if refl else (m[a], m[b], m[c]) for a, b, c in t["tris"]]
            tc.check_tile(lab, q[len(bpts):], tr)


def side_vertices(label, side, x0=F(0), y0=F(0), size=F(1)):
    """Vertices (global coordinates, including both corners) of one deformed side of the
    box [x0,x0+size] x [y0,y0+size]; side in label order (0 top, 1 right, 2 bottom, 3 left)."""
    lab = ["b"] * 4
    lab[side] = label
    pts, keys = tc.boundary("".join(lab))
    k0 = {2: 0, 1: 12, 0: 24, 3: 36}[side]
    out = set()
    for q, k in zip(pts, keys):
        if k0 <= k <= k0 + 12 or (k0 == 36 and k == 0):
            out.add((x0 + size * q[0], y0 + size * q[1]))
    return out


def check_gluing():
    """Exact: the deformed sides of neighbouring boxes coincide.  A b side meets the b side
    of the same-size neighbour; an a side meets the c sides of the two half-size
    neighbours (and conversely a c side of a half-size box is half of an a side)."""
    opp = {0: 2, 1: 3, 2: 0, 3: 1}
    off = {0: (0, 1), 1: (1, 0), 2: (0, -1), 3: (-1, 0)}
    h = F(1, 2)
    for side in range(4):
        dx, dy = off[side]
        a = side_vertices("b", side)
        b = side_vertices("b", opp[side], F(dx), F(dy))
        assert a == b, ("b/b", side)
        # two half-size neighbours across an a side
        if side in (0, 2):
            boxes = [(F(0), F(1) if side == 0 else -h), (h, F(1) if side == 0 else -h)]
        else:
            boxes = [(F(1) if side == 1 else -h, F(0)), (F(1) if side == 1 else -h, h)]
        small = set()
        for bx, by in boxes:
            small |= side_vertices("c", opp[side], bx, by, h)
        assert side_vertices("a", side) == small, ("a/cc", side)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--write", action="store_true")
    ap.add_argument("--search", action="store_true")
    ap.add_argument("--patterns", default=",".join(tc.CANONICAL))
    ap.add_argument("--seconds", type=float, default=90)
    ap.add_argument("--seed", type=int, default=11)
    args = ap.parse_args()
    if not (args.check or args.write or args.search):
        ap.print_help()
        return 2
    if args.search:
        import random
        import acute_search as srch
        d = json.load(open(DATA)) if os.path.exists(DATA) else {"tiles": {}}
        for p in args.patterns.split(","):
            v, inter, tris = srch.structured_search(p, random.Random(args.seed), time_limit=args.seconds)
            if inter is None:
                print("%s: nothing found" % p)
                continue
            D, q, res = srch.snap(p, inter, tris, max_over=v + 0.02)
            if D is None:
                print("%s: float %.6f but no rational snap passed" % (p, v))
                continue
            old = d["tiles"].get(p)
            if old is not None:
                oq = [(frac(x), frac(y)) for x, y in old["interior"]]
                ow = srch.exact_worst(tc.boundary(p)[0], oq, [tuple(x) for x in old["tris"]])
                if ow <= res["worst_aspect2"]:
                    print("%s: new %.6f not better than stored %.6f; kept" % (
                        p, math.sqrt(float(res["worst_aspect2"])), math.sqrt(float(ow))))
                    continue
            d["tiles"][p] = {"interior": [[str(x), str(y)] for x, y in q], "tris": [list(t) for t in tris],
                             "search": {"float_aspect": v, "D": D, "seconds": args.seconds, "seed": args.seed}}
            d["search_seconds"] = args.seconds
            print("%s: float %.6f, D %d, exact %.6f" % (p, v, D, math.sqrt(float(res["worst_aspect2"]))))
            save(d)
    d, tiles = load()
    an = analyse(tiles)
    check_symmetries(tiles)
    check_gluing()
    report(an)
    files = outputs(d, tiles, an)
    if args.write:
        os.makedirs(SVG_DIR, exist_ok=True)
        for path, text in files.items():
            with open(path, "w") as f:
                f.write(text)
        print("wrote %d files" % len(files))
    if args.check:
        stale = [p for p, text in files.items()
                 if not os.path.exists(p) or open(p).read() != text]
        if stale:
            print("STALE generated files (run --write):", ", ".join(os.path.relpath(s, ROOT) for s in stale))
            return 1
        print("CHECK PASSED: all 9 tiles, the point tile and their 8 symmetries pass the exact tests; "
              "sides glue (b/b, a/cc); "
              "generated files are up to date")
    return 0


if __name__ == "__main__":
    sys.exit(main())
