/* The bounding box or convex hull of a point set as a PSLG boundary (see the header).
 * All decisions are exact: the box sides by comparing coordinates with the extremes,
 * the hull by exact orientation tests, so a point that lies on the boundary is always
 * a vertex of it and never inside a segment. */
#include "domain_from_points.h"
#include "../util/grow.h"
#include "../geom/predicates.h"
#include "../tree/root_box.h"
#include "../tree/tree_key.h"
#include <math.h>
#include <stdlib.h>

typedef struct item {
    double a, b;   /* sort keys */
    uint32_t i;    /* point index */
} item;

static int cmp_item(const void *p, const void *q)
{
    const item *x = p, *y = q;
    if (x->a != y->a)
        return x->a < y->a ? -1 : 1;
    if (x->b != y->b)
        return x->b < y->b ? -1 : 1;
    return 0;
}

/* The segments of the closed cycle cyc[0..k-1] (marker 1) into a new input. */
static qtm_status make_input(qtm_context *ctx, size_t n, const double *pts, size_t nadd, const double *add,
                             const uint32_t *cyc, size_t k, qtm_input **out)
{
    uint32_t *seg = malloc(2 * k * sizeof *seg);
    int32_t *mark = malloc(k * sizeof *mark);
    qtm_input *in = NULL;
    qtm_status st = seg && mark ? qtm_input_new(ctx, 2, &in) : qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory");
    for (size_t s = 0; st == QTM_OK && s < k; s++) {
        seg[2 * s] = cyc[s];
        seg[2 * s + 1] = cyc[(s + 1) % k];
        mark[s] = 1; /* Triangle's marker for the hull boundary */
    }
    if (st == QTM_OK)
        st = qtm_input_add_points(ctx, in, n, pts);
    if (st == QTM_OK)
        st = qtm_input_add_points(ctx, in, nadd, add);
    if (st == QTM_OK)
        st = qtm_input_add_segments(ctx, in, k, seg, mark);
    free(seg);
    free(mark);
    if (st != QTM_OK) {
        qtm_input_free(in);
        in = NULL;
    }
    *out = in;
    return st;
}

/* Box: every point on a side gets a place on the counterclockwise perimeter, (side,
 * key) with the side decided half-open so each corner belongs to exactly one side. */
static qtm_status box(qtm_context *ctx, size_t n, const double *pts, qtm_input **out, size_t *nadded)
{
    double x0 = pts[0], x1 = pts[0], y0 = pts[1], y1 = pts[1];
    for (size_t i = 1; i < n; i++) {
        x0 = pts[2 * i] < x0 ? pts[2 * i] : x0;
        x1 = pts[2 * i] > x1 ? pts[2 * i] : x1;
        y0 = pts[2 * i + 1] < y0 ? pts[2 * i + 1] : y0;
        y1 = pts[2 * i + 1] > y1 ? pts[2 * i + 1] : y1;
    }
    if (n == 1)
        return qtm__fail(ctx, QTM_ERR_INPUT, "domain box: the input has a single distinct point; the box has no area");
    if (x0 == x1)
        return qtm__fail(ctx, QTM_ERR_INPUT, "domain box: all points have x = %.17g; the box has no area", x0);
    if (y0 == y1)
        return qtm__fail(ctx, QTM_ERR_INPUT, "domain box: all points have y = %.17g; the box has no area", y0);
    const double corner[4][2] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    int have[4] = {0, 0, 0, 0};
    for (size_t i = 0; i < n; i++)
        for (int c = 0; c < 4; c++)
            if (pts[2 * i] == corner[c][0] && pts[2 * i + 1] == corner[c][1])
                have[c] = 1;
    double add[8];
    size_t nadd = 0;
    item *it = malloc((n + 4) * sizeof *it);
    uint32_t *cyc = malloc((n + 4) * sizeof *cyc);
    if (!it || !cyc) {
        free(it);
        free(cyc);
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory building the box of %zu points", n);
    }
    size_t k = 0;
    for (size_t j = 0; j < n + 4; j++) {
        double x, y;
        if (j < n) {
            x = pts[2 * j];
            y = pts[2 * j + 1];
        } else if (!have[j - n]) {
            x = add[2 * nadd] = corner[j - n][0];
            y = add[2 * nadd + 1] = corner[j - n][1];
            nadd++;
        } else {
            continue;
        }
        uint32_t idx = j < n ? (uint32_t)j : (uint32_t)(n + nadd - 1);
        if (y == y0 && x < x1)
            it[k++] = (item){0, x, idx};
        else if (x == x1 && y < y1)
            it[k++] = (item){1, y, idx};
        else if (y == y1 && x > x0)
            it[k++] = (item){2, -x, idx};
        else if (x == x0 && y > y0)
            it[k++] = (item){3, -y, idx};
    }
    qsort(it, k, sizeof *it, cmp_item);
    for (size_t j = 0; j < k; j++)
        cyc[j] = it[j].i;
    free(it);
    *nadded = nadd;
    qtm_status st = make_input(ctx, n, pts, nadd, add, cyc, k, out);
    free(cyc);
    return st;
}

/* A point strictly inside the hull but within rounding of a hull edge (a rotated
 * lattice: the points (i cos a, i sin a) of its bottom row are collinear only before
 * rounding, so the exact hull passes through some and leaves the others 1e-17 inside)
 * would be a feature closer to that edge than any box the mesher can make: its finest
 * box is 2^12 ulps of the root box's largest coordinate, and a vertex's leaf must be
 * under 1 / (2 sqrt 2) of its distance to the nearest foreign feature (C1, C3), so a
 * point within sqrt 2 (first attempt) to sqrt 32 (last) boxes of the level above the
 * finest of a hull edge is refused as too fine for double precision. Such a point is put on the boundary instead: each hull edge AB gets the
 * points within tol (SNAP_ULPS, SNAP_EXT) of it that project strictly inside it, in
 * order along AB, as boundary vertices
 * between A and B. The boundary then passes through them with reflex angles of 180
 * degrees plus at most ~2 tol / |AB| radians; it stays within tol of the exact hull and
 * every other point stays strictly inside (a point between AB and its new chain would be
 * within tol of AB: it is on the chain). A point near two edges goes to the nearer
 * one. When nothing is that close (every input before this rule), the cycle is the
 * exact hull's. */
#define SNAP_BOXES 4.0 /* tol in finest boxes: the first separation the mesher tries needs
                        * sqrt 2 boxes of the level above the finest, 2.83 (SEPS) */

typedef struct snapc {
    double t;    /* along the edge */
    uint32_t e;  /* edge: h[e] -> h[e + 1] */
    uint32_t i;  /* point */
} snapc;

static int cmp_snap(const void *p, const void *q)
{
    const snapc *x = p, *y = q;
    if (x->e != y->e)
        return x->e < y->e ? -1 : 1;
    if (x->t != y->t)
        return x->t < y->t ? -1 : 1;
    return x->i < y->i ? -1 : x->i > y->i;
}

/* it: the points sorted by (x, y); *h: the hull cycle of *k vertices (array of 2n). */
static qtm_status snap_near_hull(qtm_context *ctx, size_t n, const double *pts, const item *it, uint32_t **hp,
                                 size_t *kp)
{
    uint32_t *h = *hp;
    size_t k = *kp;
    qtm_root r; /* the mesher's root box and finest level (the same points) */
    if (qtm_root_init(&r, 2, n, pts, qtm_key_max_level(2)))
        return QTM_OK; /* not finite or no extent: refused later, by the mesher */
    const double tol = SNAP_BOXES * ldexp(r.side, -r.finest);
    unsigned char *on = calloc(n, 1);
    double *best = malloc(n * sizeof *best);
    snapc *c = NULL;
    size_t nc = 0, ccap = 0;
    if (!on || !best) {
        free(on);
        free(best);
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory building the hull of %zu points", n);
    }
    for (size_t j = 0; j < k; j++)
        on[h[j]] = 1;
    for (size_t i = 0; i < n; i++)
        best[i] = INFINITY;
    qtm_status st = QTM_OK;
    /* per edge, the points of its x slab (expanded by tol): the lower and the upper
     * chain each cover [x0, x1] once, so this scans each point about twice (plus the
     * columns of vertical edges) */
    for (int pass = 0; pass < 2 && st == QTM_OK; pass++) {
        for (size_t e = 0; e < k && st == QTM_OK; e++) {
            const double *A = pts + 2 * (size_t)h[e], *B = pts + 2 * (size_t)h[(e + 1) % k];
            double ux = B[0] - A[0], uy = B[1] - A[1], uu = ux * ux + uy * uy, len = sqrt(uu);
            double lo = fmin(A[0], B[0]) - tol, hi = fmax(A[0], B[0]) + tol;
            size_t a = 0, b = n; /* first point with x >= lo */
            while (a < b) {
                size_t mid = a + (b - a) / 2;
                if (it[mid].a < lo)
                    a = mid + 1;
                else
                    b = mid;
            }
            for (size_t j = a; j < n && it[j].a <= hi; j++) {
                uint32_t i = it[j].i;
                if (on[i])
                    continue;
                const double *P = pts + 2 * (size_t)i;
                double wx = P[0] - A[0], wy = P[1] - A[1];
                double d = fabs(ux * wy - uy * wx) / len, tt = (ux * wx + uy * wy) / uu;
                if (!(d <= tol) || !(tt > 0 && tt < 1))
                    continue;
                if (pass == 0) { /* the nearest edge of each point */
                    best[i] = fmin(best[i], d);
                    continue;
                }
                if (d != best[i])
                    continue;
                best[i] = -1; /* taken (ties: the first edge) */
                if (qtm__grow((void **)&c, &ccap, nc + 1, sizeof *c, 64)) {
                    st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory building the hull of %zu points", n);
                    break;
                }
                c[nc++] = (snapc){tt, (uint32_t)e, i};
            }
        }
    }
    if (st == QTM_OK && nc) {
        qsort(c, nc, sizeof *c, cmp_snap);
        uint32_t *nh = malloc((k + nc) * sizeof *nh);
        if (!nh) {
            st = qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory building the hull of %zu points", n);
        } else {
            size_t m = 0, q = 0;
            for (size_t e = 0; e < k; e++) {
                nh[m++] = h[e];
                while (q < nc && c[q].e == e)
                    nh[m++] = c[q++].i;
            }
            free(h);
            *hp = nh;
            *kp = m;
        }
    }
    free(c);
    free(on);
    free(best);
    return st;
}

/* Hull: Andrew's monotone chain over the points sorted by (x, y), popping only on a
 * strict right turn so that points exactly on a hull edge stay in the chain. (With
 * all points collinear the two chains would retrace each other; that case is refused
 * first.) A point in the leftmost or rightmost column that is not a hull corner is
 * pushed on the upper chain while collinear and popped at the next point, which lies
 * strictly to its side. */
static qtm_status hull(qtm_context *ctx, size_t n, const double *pts, qtm_input **out, size_t *nadded)
{
    if (n == 1)
        return qtm__fail(ctx, QTM_ERR_INPUT, "domain hull: the input has a single distinct point; the hull has no "
                                             "area");
    item *it = malloc(n * sizeof *it);
    uint32_t *h = malloc(2 * n * sizeof *h);
    if (!it || !h) {
        free(it);
        free(h);
        return qtm__fail(ctx, QTM_ERR_NOMEM, "out of memory building the hull of %zu points", n);
    }
    for (size_t i = 0; i < n; i++)
        it[i] = (item){pts[2 * i], pts[2 * i + 1], (uint32_t)i};
    qsort(it, n, sizeof *it, cmp_item);
    const double *first = pts + 2 * (size_t)it[0].i, *last = pts + 2 * (size_t)it[n - 1].i;
    int flat = 1;
    for (size_t i = 1; flat && i + 1 < n; i++)
        flat = qtm_pred_orient2d(first, last, pts + 2 * (size_t)it[i].i) == 0;
    if (flat) {
        free(it);
        free(h);
        return qtm__fail(ctx, QTM_ERR_INPUT, "domain hull: the points are collinear; the hull has no area");
    }
    size_t k = 0;
    for (int pass = 0; pass < 2; pass++) {
        size_t base = k; /* the chain so far stays; the new one starts at its last point */
        for (size_t j = 0; j < n; j++) {
            uint32_t v = it[pass == 0 ? j : n - 1 - j].i;
            while (k >= base + 2 &&
                   qtm_pred_orient2d(pts + 2 * (size_t)h[k - 2], pts + 2 * (size_t)h[k - 1], pts + 2 * (size_t)v) < 0)
                k--;
            h[k++] = v;
        }
        k--; /* the last point starts the other chain (or is the first point again) */
    }
    qtm_status st = snap_near_hull(ctx, n, pts, it, &h, &k);
    free(it);
    *nadded = 0;
    if (st == QTM_OK)
        st = make_input(ctx, n, pts, 0, NULL, h, k, out);
    free(h);
    return st;
}

qtm_status qtm_domain_from_points(qtm_context *ctx, int domain, size_t n, const double *pts, qtm_input **out,
                                  size_t *nadded)
{
    *out = NULL;
    *nadded = 0;
    if (n == 0)
        return qtm__fail(ctx, QTM_ERR_INPUT, "the input has no points");
    if (domain == QTM_DOMAIN_BOX)
        return box(ctx, n, pts, out, nadded);
    if (domain == QTM_DOMAIN_HULL)
        return hull(ctx, n, pts, out, nadded);
    return qtm__fail(ctx, QTM_ERR_USAGE, "domain %d is not a box or hull domain", domain);
}
