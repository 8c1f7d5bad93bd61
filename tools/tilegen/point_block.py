#!/usr/bin/env python3
"""The point block of Theorem 4 (docs/theorem4.md, Sec. 2): exact check and C generation.

A 2x2 block of boxes of side l (here the unit square, so l = 1/2) whose boundary has a
vertex at every multiple of 1/6 (the b sides of the twelve boxes of side l around it),
triangulated by one of several *variants*; each variant has one interior vertex that
carries the input point and may move anywhere in a closed square (its *cell*, centre c,
half-side r, block units) with every triangle keeping aspect <= 5/3.

  python3 tools/tilegen/point_block.py --check   exact check of point_block.json and that
                                                 the generated C file is up to date
  python3 tools/tilegen/point_block.py --write   regenerate src/construct/theorem4_block.c
  python3 tools/tilegen/point_block.py --snap    snap point_block_raw.json (the search's
                                                 float result) to 1/DEN and store the
                                                 exactly checked variants in point_block.json

Standard library only (exact Fractions).  The search is point_block_search.py.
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

DATA = os.path.join(HERE, "point_block.json")
RAW = os.path.join(HERE, "point_block_raw.json")
C_OUT = os.path.join(ROOT, "src", "construct", "theorem4_block.c")

# The offsets to cover: the block centre is the l-grid point nearest the input point,
# so the offset is at most l/2 = 1/4 (block units) per axis; COVER leaves a margin for
# the rounding of the point's grid coordinate.
COVER = F(51, 200)
CELL_SPACING = F(1, 25)
CELL_OVERLAP = F(1, 1000)
DEN = 3600


def block_boundary():
    """The 24 boundary vertices, counterclockwise from (0,0), at multiples of 1/6."""
    pts = []
    for i in range(6):
        pts.append((F(i, 6), F(0)))
    for i in range(6):
        pts.append((F(1), F(i, 6)))
    for i in range(6):
        pts.append((F(6 - i, 6), F(1)))
    for i in range(6):
        pts.append((F(0), F(6 - i, 6)))
    return pts


# ---------------------------------------------------------------- symmetries
def transform(t, p):
    """Image of point p under t = refl*4 + k: x -> 1-x if refl, then k counterclockwise
    quarter turns about (1/2, 1/2) (the convention of acute_tiles.h)."""
    x, y = p
    if t >= 4:
        x = 1 - x
    for _ in range(t % 4):
        x, y = 1 - y, x
    return (x, y)


def cells_of(variants):
    """All 8 images of every variant's cell: (centre offset x, y, half-side)."""
    out = []
    for v in variants:
        c = (F(1, 2) + v["c"][0], F(1, 2) + v["c"][1])
        for t in range(8):
            q = transform(t, c)
            out.append((q[0] - F(1, 2), q[1] - F(1, 2), v["r"]))
    return out


def check_cover(variants):
    """Exact: the closed cells (with their images) cover [-COVER, COVER]^2.  The cells
    are axis-parallel squares, so it suffices that every rectangle of the grid of all
    their side coordinates (clipped to the square) lies in one cell."""
    cells = cells_of(variants)
    xs = {-COVER, COVER}
    for cx, cy, r in cells:
        for z in (cx - r, cx + r, cy - r, cy + r):
            if -COVER < z < COVER:
                xs.add(z)
    xs = sorted(xs)
    for i in range(len(xs) - 1):
        for j in range(len(xs) - 1):
            x0, x1, y0, y1 = xs[i], xs[i + 1], xs[j], xs[j + 1]
            if not any(cx - r <= x0 and x1 <= cx + r and cy - r <= y0 and y1 <= cy + r
                       for cx, cy, r in cells):
                raise AssertionError("point block: [%s,%s]x[%s,%s] not covered" % (x0, x1, y0, y1))
    return len(xs)


# ---------------------------------------------------------------- exact check
def delta_ok(pts, tris, v, rest, r):
    """Exact: every triangle incident to v keeps aspect <= 5/3 (and positive
    orientation) with v at each corner of the square of half-side r around rest.  The
    good positions of v for one triangle form a convex set (docs/acute-tiles.md), so
    the corners cover the square; the other triangles do not move."""
    inc = [t for t in tris if v in t]
    worst = F(0)
    for dx in (-r, r):
        for dy in (-r, r):
            q = list(pts)
            q[v] = (rest[0] + dx, rest[1] + dy)
            for (i, j, k) in inc:
                if not tc.aspect_le(q[i], q[j], q[k], tc.ASPECT_MAX):
                    return None
                worst = max(worst, tc.aspect2(q[i], q[j], q[k]))
    return worst


def check_variant(v):
    """Exact check of one variant; returns its figures or raises AssertionError."""
    bpts = block_boundary()
    pts = bpts + v["interior"]
    rest = (F(1, 2) + v["c"][0], F(1, 2) + v["c"][1])
    if pts[v["vertex"]] != rest:
        raise AssertionError("point vertex not at the cell centre")
    res = tc.check_tile("block", v["interior"], v["tris"], bpts=bpts)
    cell = delta_ok(pts, v["tris"], v["vertex"], rest, v["r"])
    if cell is None:
        raise AssertionError("cell (%s, %s) r %s: an incident triangle exceeds 5/3" % (v["c"][0], v["c"][1], v["r"]))
    others = [t for t in v["tris"] if v["vertex"] not in t]
    other = max(tc.aspect2(pts[i], pts[j], pts[k]) for i, j, k in others)
    return dict(res, cell_worst2=cell, other_worst2=other)


def load():
    with open(DATA) as f:
        d = json.load(f)
    out = []
    for v in d["variants"]:
        out.append({"c": (F(v["c"][0]), F(v["c"][1])), "r": F(v["r"]), "vertex": v["vertex"],
                    "interior": [(F(x), F(y)) for x, y in v["interior"]],
                    "tris": [tuple(t) for t in v["tris"]], "float_delta": v.get("float_delta")})
    return d, out


def snap():
    raw = json.load(open(RAW))["cells_float"]
    out = []
    for v in raw:
        c = (F(v["c"][0]), F(v["c"][1]))
        nb = len(block_boundary())
        inter = [(F(round(x * DEN), DEN), F(round(y * DEN), DEN)) for x, y in v["interior"]]
        inter[v["vertex"] - nb] = (F(1, 2) + c[0], F(1, 2) + c[1])
        var = {"c": c, "r": F(v["r"]), "vertex": v["vertex"], "interior": inter,
               "tris": [tuple(t) for t in v["tris"]], "float_delta": v["float_delta"]}
        check_variant(var)
        out.append(var)
    out.sort(key=lambda v: (v["c"][0], v["c"][1], v["r"]))
    d = {"den": DEN, "variants": [{"c": [str(v["c"][0]), str(v["c"][1])], "r": str(v["r"]), "vertex": v["vertex"],
                                   "float_delta": v["float_delta"],
                                   "interior": [[str(x), str(y)] for x, y in v["interior"]],
                                   "tris": [list(t) for t in v["tris"]]} for v in out]}
    with open(DATA, "w") as f:
        json.dump(d, f, indent=0, sort_keys=True)
        f.write("\n")
    return out


# ---------------------------------------------------------------- C generation
C_ACCESSOR = r'''
/* ---- accessor (hand-written part of the generator's template) ---------------- */

/* (x, y) * den under transform t (acute_tiles.h): x -> den - x if t >= 4, then t % 4
 * counterclockwise quarter turns (x, y) -> (den - y, x). */
static void block_map(int t, long den, long *x, long *y)
{
    if (t >= 4)
        *x = den - *x;
    for (int k = 0; k < t % 4; k++) {
        long tx = den - *y;
        *y = *x;
        *x = tx;
    }
}

void qtm_theorem4_block_cells_init(qtm_theorem4_block_cells *cells)
{
    int n = 0;
    for (int i = 0; i < qtm_theorem4_block_nvariants; i++) {
        const qtm_theorem4_block_variant *c = &qtm_theorem4_block_variants[i];
        for (int t = 0; t < 8 && n < QTM_THEOREM4_BLOCK_MAX_CELLS; t++, n++) {
            long x = c->cden + 2L * c->cx, y = c->cden + 2L * c->cy; /* rest * 2 cden */
            block_map(t, 2L * c->cden, &x, &y);
            cells->ox[n] = (double)(x - c->cden) / (2.0 * c->cden);
            cells->oy[n] = (double)(y - c->cden) / (2.0 * c->cden);
            cells->r[n] = (double)c->r / c->cden;
        }
    }
    cells->n = n;
}

int qtm_theorem4_block_get(double dx, double dy, qtm_theorem4_block_inst *out)
{
    qtm_theorem4_block_cells cells;
    qtm_theorem4_block_cells_init(&cells);
    return qtm_theorem4_block_find(&cells, dx, dy, out);
}

int qtm_theorem4_block_find(const qtm_theorem4_block_cells *cells, double dx, double dy, qtm_theorem4_block_inst *out)
{
    int best = -1;
    double broom = 1e-9;
    for (int k = 0; k < cells->n; k++) {
        double ax = fabs(dx - cells->ox[k]), ay = fabs(dy - cells->oy[k]);
        double room = cells->r[k] - (ax > ay ? ax : ay);
        if (room > broom) {
            broom = room;
            best = k;
        }
    }
    if (best < 0)
        return -1;
    if (!out)
        return 0;
    const int bv = best / 8, bt = best % 8;
    const qtm_theorem4_block_variant *c = &qtm_theorem4_block_variants[bv];
    const int refl = bt >= 4;
    out->variant = bv;
    out->transform = bt;
    out->nv = c->nv;
    out->nt = c->nt;
    out->point_vertex = c->point_vertex;
    for (int i = 0; i < c->nv; i++) {
        long x = c->num[i][0], y = c->num[i][1];
        block_map(bt, c->den, &x, &y);
        out->v[i][0] = (double)x / c->den;
        out->v[i][1] = (double)y / c->den;
        if (i < QTM_THEOREM4_BLOCK_NB) {
            out->six[i][0] = (int)(6 * x / c->den);
            out->six[i][1] = (int)(6 * y / c->den);
        }
    }
    out->rest[0] = out->v[c->point_vertex][0];
    out->rest[1] = out->v[c->point_vertex][1];
    out->r = (double)c->r / c->cden;
    for (int j = 0; j < c->nt; j++) {
        out->tri[j][0] = c->tri[j][0];
        out->tri[j][1] = refl ? c->tri[j][2] : c->tri[j][1]; /* a reflection reverses orientation */
        out->tri[j][2] = refl ? c->tri[j][1] : c->tri[j][2];
    }
    return 0;
}
'''


def lcm(a, b):
    return a * b // math.gcd(a, b)


def gen_c(variants, figs):
    L = []
    w = L.append
    maxv = max(len(block_boundary()) + len(v["interior"]) for v in variants)
    maxt = max(len(v["tris"]) for v in variants)
    w("/* GENERATED by tools/tilegen/point_block.py --write from tools/tilegen/point_block.json.")
    w(" * Do not edit: change the generator or the data and regenerate; re-check with")
    w(" * python3 tools/tilegen/point_block.py --check.  See docs/theorem4.md, Sec. 2.")
    w(" *")
    w(" * The point block: %d variants (cells, up to the 8 symmetries of the square) covering" % len(variants))
    w(" * every offset of the input point up to %s of the block side from its centre; in" % COVER)
    w(" * each, every triangle has aspect <= 5/3 with the point anywhere in the cell (exact). */")
    w('#include "theorem4_block.h"')
    w("")
    w("#include <math.h>")
    w("")
    w("#if QTM_THEOREM4_BLOCK_MAX_VERTS < %d || QTM_THEOREM4_BLOCK_MAX_TRIS < %d" % (maxv, maxt))
    w("#error acute_block.h limits too small for the generated table")
    w("#endif")
    w("")
    w("const double qtm_theorem4_block_cover = %s; /* %s */" % (float(COVER), COVER))
    w("const int qtm_theorem4_block_nvariants = %d;" % len(variants))
    w("")
    w("const qtm_theorem4_block_variant qtm_theorem4_block_variants[] = {")
    for v, f in zip(variants, figs):
        pts = block_boundary() + v["interior"]
        den = 1
        for x, y in pts:
            den = lcm(lcm(den, x.denominator), y.denominator)
        cden = lcm(lcm(v["c"][0].denominator, v["c"][1].denominator), v["r"].denominator)
        w("    /* cell centre (%s, %s), half-side %s: %d vertices, %d triangles; worst aspect %.6f at" %
          (v["c"][0], v["c"][1], v["r"], len(pts), len(v["tris"]), math.sqrt(float(f["worst_aspect2"]))))
        w("     * rest, %.6f (incident, cell corners), others %.6f; angles %.2f..%.2f deg at rest */" %
          (math.sqrt(float(f["cell_worst2"])), math.sqrt(float(f["other_worst2"])), f["min_angle"], f["max_angle"]))
        w("    {%d, %d, %d, %d, %d, %d, %d," % (int(v["c"][0] * cden), int(v["c"][1] * cden), int(v["r"] * cden), cden,
                                            len(pts), len(v["tris"]), den))
        w("     {" + ", ".join("{%d, %d}" % (int(x * den), int(y * den)) for x, y in pts) + "},")
        w("     {" + ", ".join("{%d, %d, %d}" % t for t in v["tris"]) + "},")
        w("     %d, %.6f, %.6f}," % (v["vertex"], math.sqrt(float(f["worst_aspect2"])), math.sqrt(float(f["cell_worst2"]))))
    w("};")
    w(C_ACCESSOR)
    return "\n".join(L)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--write", action="store_true")
    ap.add_argument("--snap", action="store_true")
    a = ap.parse_args()
    if a.snap:
        snap()
    d, variants = load()
    figs = [check_variant(v) for v in variants]
    ngrid = check_cover(variants)
    worst = max(max(f["worst_aspect2"], f["cell_worst2"]) for f in figs)
    print("point block: %d variants, all exact checks passed; offsets up to %s covered (grid %d);"
          " worst aspect %.6f (over every cell), %d..%d triangles" %
          (len(variants), COVER, ngrid, math.sqrt(float(worst)), min(len(v["tris"]) for v in variants),
           max(len(v["tris"]) for v in variants)))
    text = gen_c(variants, figs) + "\n"
    if a.write:
        with open(C_OUT, "w") as f:
            f.write(text)
        print("wrote", C_OUT)
    elif a.check:
        cur = open(C_OUT).read() if os.path.exists(C_OUT) else ""
        if cur != text:
            print("FAIL: %s is not up to date (run --write)" % C_OUT)
            sys.exit(1)
        print("generated file up to date")


if __name__ == "__main__":
    main()
