/* The bounding box or convex hull of a point set as a PSLG boundary (see the header).
 * All decisions are exact: the box sides by comparing coordinates with the extremes,
 * the hull by exact orientation tests, so a point that lies on the boundary is always
 * a vertex of it and never inside a segment. */
#include "domain_from_points.h"
#include "../geom/predicates.h"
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
        return qtm__fail(ctx, QTM_ERR_INPUT, "--domain box: the input has a single distinct point; the box has no area");
    if (x0 == x1)
        return qtm__fail(ctx, QTM_ERR_INPUT, "--domain box: all points have x = %.17g; the box has no area", x0);
    if (y0 == y1)
        return qtm__fail(ctx, QTM_ERR_INPUT, "--domain box: all points have y = %.17g; the box has no area", y0);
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

/* Hull: Andrew's monotone chain over the points sorted by (x, y), popping only on a
 * strict right turn so that points exactly on a hull edge stay in the chain. (With
 * all points collinear the two chains would retrace each other; that case is refused
 * first.) A point in the leftmost or rightmost column that is not a hull corner is
 * pushed on the upper chain while collinear and popped at the next point, which lies
 * strictly to its side. */
static qtm_status hull(qtm_context *ctx, size_t n, const double *pts, qtm_input **out, size_t *nadded)
{
    if (n == 1)
        return qtm__fail(ctx, QTM_ERR_INPUT, "--domain hull: the input has a single distinct point; the hull has no "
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
        return qtm__fail(ctx, QTM_ERR_INPUT, "--domain hull: the points are collinear; the hull has no area");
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
    free(it);
    *nadded = 0;
    qtm_status st = make_input(ctx, n, pts, 0, NULL, h, k, out);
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
